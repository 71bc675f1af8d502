#pragma once
/// \file The GUI library's C entry point, looked up with dlsym() by teleop-console.

/// Runs the GUI (creates the QApplication); returns the process exit code.
extern "C" int teleop_gui_main(int argc, char** argv);
