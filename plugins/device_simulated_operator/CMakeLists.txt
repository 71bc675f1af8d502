# device_simulated_operator: a simulated human on a Touch-class haptic device model.
# libhersheyfont (libhersheyfont-dev) loads the glyphs from hershey-fonts-data at configure time
# of the block. Its static archive is not position independent, so the shared library is used:
# run-time packages libhersheyfont0 + hershey-fonts-data.
find_library(HERSHEYFONT_LIBRARY NAMES hersheyfont REQUIRED)
find_path(HERSHEYFONT_INCLUDE_DIR hersheyfont.h REQUIRED)

teleop_add_plugin(device_simulated_operator
  LIBRARY teleop_operator
  LIBRARY_SOURCES src/glyphs.cpp src/params.cpp src/population.cpp src/hand_operator.cpp
                  src/haptic_device.cpp src/simulated_operator.cpp src/freehand.cpp
  PRIVATE_INCLUDES ${HERSHEYFONT_INCLUDE_DIR}
  PRIVATE_LINKS ${HERSHEYFONT_LIBRARY}
  INFO_HEADER teleop/operator/simulated_operator.h
  INFO_FUNCTION teleop::op::block_info
  FACTORY teleop::op::create_device)
