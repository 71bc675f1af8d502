# feedback_measured_cosh: the paper's measurement-based hyperbolic-cosine force mapping
# (Scenario A). Qt-free library + thin Qt plugin.
teleop_add_plugin(feedback_measured_cosh
  LIBRARY teleop_feedback_measured_cosh
  LIBRARY_SOURCES src/measured_cosh.cpp
  INFO_HEADER teleop/measured_cosh/measured_cosh.h
  INFO_FUNCTION teleop::measured_cosh::block_info
  FACTORY teleop::measured_cosh::make_feedback)
