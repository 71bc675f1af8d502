# controller_estimated_bound: scenario D (issue #20). The admittance controller's filter and
# gravity compensation (teleop_admittance) with an online surface estimate and a predictive
# force bound instead of the reference saturation. teleop_estimated_bound is Qt-free; the plugin
# module is a thin QObject forwarding to make_controller().
add_library(teleop_estimated_bound STATIC
  src/surface_estimator.cpp
  src/tracking_model.cpp
  src/predictive_bound.cpp
  src/controller.cpp
)
target_include_directories(teleop_estimated_bound PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(teleop_estimated_bound PUBLIC teleop_admittance teleop_core)

teleop_add_plugin(controller_estimated_bound
  LIBRARY teleop_estimated_bound
  INFO_HEADER teleop/estimated_bound/controller.h
  INFO_FUNCTION teleop::estimated_bound::block_info
  FACTORY teleop::estimated_bound::make_controller)
