mannequin_library(io_render DEPS mannequin::io mannequin::io_mesh mannequin::io_report mannequin::body mannequin::retarget PNG::PNG ZLIB::ZLIB nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
# OpenCV drawing and video go through plugins loaded on first use (draw_plugin.h and
# video_plugin.h say why): the CLI links no OpenCV library.
add_subdirectory(draw)
add_subdirectory(video)
add_dependencies(io_render mannequin_render_plugin mannequin_video_plugin)
foreach(plugin RENDER VIDEO)
  string(TOLOWER ${plugin} name)
  set(target mannequin_${name}_plugin)
  target_compile_definitions(io_render PRIVATE
    MANNEQUIN_${plugin}_PLUGIN_BUILD_PATH="$<TARGET_FILE:${target}>"
    MANNEQUIN_${plugin}_PLUGIN_FILE_NAME="$<TARGET_FILE_NAME:${target}>"
    MANNEQUIN_${plugin}_PLUGIN_INSTALL_PATH="${CMAKE_INSTALL_PREFIX}/lib/mannequin/$<TARGET_FILE_NAME:${target}>")
endforeach()
