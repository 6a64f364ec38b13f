mannequin_library(io_mesh DEPS mannequin::io mannequin::io_legacy mannequin::body TinyGLTF::TinyGLTF ${CMAKE_DL_LIBS})
# FBX and Collada go through a plugin loaded on first use (assimp_plugin.h says why).
add_subdirectory(assimp)
add_dependencies(io_mesh mannequin_assimp_plugin)
target_compile_definitions(io_mesh PRIVATE
  MANNEQUIN_ASSIMP_PLUGIN_BUILD_PATH="$<TARGET_FILE:mannequin_assimp_plugin>"
  MANNEQUIN_ASSIMP_PLUGIN_FILE_NAME="$<TARGET_FILE_NAME:mannequin_assimp_plugin>"
  MANNEQUIN_ASSIMP_PLUGIN_INSTALL_PATH="${CMAKE_INSTALL_PREFIX}/lib/mannequin/$<TARGET_FILE_NAME:mannequin_assimp_plugin>")
