# sim/: the Simbody remote scene (issue 3).
#   teleop_sim_model  URDF loading, Eigen kinematics, DLS IK, board contact law, F/T sensor model.
#                     No Simbody: ordinary flags (C++20, NDEBUG in release builds).
#   teleop_sim        the Simbody multibody scene (arm_scene.cpp), the only code that includes
#                     Simbody headers. Its public header is Simbody-free (pimpl).
find_package(Simbody REQUIRED)
find_package(urdfdom REQUIRED)

add_library(teleop_sim_model STATIC
  src/arm_model.cpp
  src/kinematics.cpp
  src/dls_ik.cpp
  src/board_contact.cpp
  src/chalk.cpp
  src/ft_sensor.cpp
  src/resources.cpp
)
target_include_directories(teleop_sim_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(teleop_sim_model PUBLIC teleop_core PRIVATE urdfdom::urdfdom_model)
# For now the bundled robot is located through the source tree (see resources.cpp).
target_compile_definitions(teleop_sim_model PRIVATE
  TELEOP_SOURCE_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources")

add_library(teleop_sim STATIC src/arm_scene.cpp)
target_link_libraries(teleop_sim
  PUBLIC teleop_sim_model
  PRIVATE SimTKsimbody SimTKmath SimTKcommon)
# Debian's SimTKcommon is built without NDEBUG and its class layouts depend on it: every
# translation unit that includes Simbody headers is compiled with -UNDEBUG
# (../shared/platform-notes.md).
target_compile_options(teleop_sim PRIVATE -UNDEBUG)
# Simbody 3.7's headers are not C++20-clean (its generic comparison operators become ambiguous
# with C++20's rewritten operator== candidates), so this TU is built as C++17. The headers it
# includes from teleop_core/teleop_sim_model use nothing newer; libstdc++ has one ABI for both.
set_target_properties(teleop_sim PROPERTIES CXX_STANDARD 17)
