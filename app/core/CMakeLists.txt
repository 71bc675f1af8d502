# teleop_core: math, clock, block interfaces, parameter tables, signal types and lock-free rings.
# Depends on Eigen only: no Qt, no Simbody (checked by tests/layering).
# A shared library (libteleop-core.so): the console, its plugins and the engine share one copy.
add_library(teleop_core SHARED
  src/param.cpp
  src/param_fields.cpp
  src/names.cpp
  src/clock.cpp
  src/mapping.cpp
  src/teleop_modes.cpp
  src/tremor_filter.cpp
  src/orientation_filter.cpp
  src/contact_classifier.cpp
  src/safety_supervisor.cpp
  src/master_safety.cpp
  src/remote_safety.cpp
  src/passivity.cpp
  src/servo_link.cpp
)
target_include_directories(teleop_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(teleop_core PUBLIC Eigen3::Eigen)
teleop_private_shared_library(teleop_core teleop-core)
