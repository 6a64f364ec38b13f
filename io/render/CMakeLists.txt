mannequin_library(io_render DEPS mannequin::io mannequin::io_mesh mannequin::io_report mannequin::body mannequin::retarget opencv::core opencv::imgproc PNG::PNG ZLIB::ZLIB nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
# Video goes through a plugin loaded on first use (video_plugin.h says why).
add_subdirectory(video)
add_dependencies(io_render mannequin_video_plugin)
target_compile_definitions(io_render PRIVATE
  MANNEQUIN_VIDEO_PLUGIN_BUILD_PATH="$<TARGET_FILE:mannequin_video_plugin>"
  MANNEQUIN_VIDEO_PLUGIN_FILE_NAME="$<TARGET_FILE_NAME:mannequin_video_plugin>"
  MANNEQUIN_VIDEO_PLUGIN_INSTALL_PATH="${CMAKE_INSTALL_PREFIX}/lib/mannequin/$<TARGET_FILE_NAME:mannequin_video_plugin>")
