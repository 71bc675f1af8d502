#pragma once
/// \file What every Qt Test of the GUI does first: the GL format the console asks for, and a main
/// window shown on the Xvfb screen.
#include <QSurfaceFormat>
#include <QTest>

#include "main_window.h"

namespace teleop::gui::test {

/// The console's GL format (OSG in Debian is a fixed-function build: a compatibility profile).
inline void use_console_gl_format() {
  QSurfaceFormat f = QSurfaceFormat::defaultFormat();
  f.setProfile(QSurfaceFormat::CompatibilityProfile);
  f.setDepthBufferSize(24);
  QSurfaceFormat::setDefaultFormat(f);
}

/// Shows `w` and waits until the X server has exposed it; false after Qt Test's timeout.
[[nodiscard]] inline bool show_and_wait(MainWindow& w) {
  w.show();
  return QTest::qWaitForWindowExposed(&w);
}

}  // namespace teleop::gui::test
