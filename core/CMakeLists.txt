# The one project exception type, visible to every floor.
add_library(core INTERFACE)
add_library(mannequin::core ALIAS core)
target_include_directories(core INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/mannequin>)
mannequin_install(core)
