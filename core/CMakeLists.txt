# What every floor shares: the one project exception type (error.h), frame ranges and the one
# rigid transform (rigid_transform.h, Eigen only).
add_library(core INTERFACE)
add_library(mannequin::core ALIAS core)
target_include_directories(core INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/mannequin>)
target_link_libraries(core INTERFACE Eigen3::Eigen)
mannequin_install(core)
