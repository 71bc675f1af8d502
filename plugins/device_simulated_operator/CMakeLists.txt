# device_simulated_operator: a simulated human on a Touch-class haptic device model.
# libhersheyfont (libhersheyfont-dev) loads the glyphs from hershey-fonts-data at configure time
# of the block. Its static archive is not position independent, so the shared library is used:
# run-time packages libhersheyfont0 + hershey-fonts-data.
find_library(HERSHEYFONT_LIBRARY NAMES hersheyfont REQUIRED)
find_path(HERSHEYFONT_INCLUDE_DIR hersheyfont.h REQUIRED)

teleop_add_folder_plugin(teleop_operator
  PRIVATE_INCLUDES ${HERSHEYFONT_INCLUDE_DIR} PRIVATE_LINKS ${HERSHEYFONT_LIBRARY})
