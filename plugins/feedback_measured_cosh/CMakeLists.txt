# feedback_measured_cosh: the paper's measurement-based hyperbolic-cosine force mapping
# (Scenario A). Qt-free library + thin Qt plugin.
add_library(teleop_feedback_measured_cosh STATIC src/measured_cosh.cpp)
target_include_directories(teleop_feedback_measured_cosh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(teleop_feedback_measured_cosh PUBLIC teleop_core)

teleop_add_plugin(feedback_measured_cosh
  LIBRARY teleop_feedback_measured_cosh
  INFO_HEADER teleop/measured_cosh/measured_cosh.h
  INFO_FUNCTION teleop::measured_cosh::block_info
  FACTORY teleop::measured_cosh::make_feedback)
