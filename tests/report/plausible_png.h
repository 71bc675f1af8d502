#pragma once
/// \file The check every figure teleop-report writes must pass: a real picture, not a blank.
#include <gtest/gtest.h>

#include <QImage>
#include <QSet>
#include <QString>

namespace teleop::report::test {

/// A PNG of at least 1000 x 500 px with many colours (not blank or flat).
inline void expect_plausible_png(const QString& path) {
  SCOPED_TRACE(path.toStdString());
  const QImage image(path);
  ASSERT_FALSE(image.isNull());
  EXPECT_GE(image.width(), 1000);
  EXPECT_GE(image.height(), 500);
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); y += 3) {
    for (int x = 0; x < image.width(); x += 3) colours.insert(image.pixel(x, y));
  }
  EXPECT_GE(colours.size(), 200) << "looks like a blank or flat image";
}

}  // namespace teleop::report::test
