# The render plugin (io/render/draw_plugin.h says why OpenCV is not linked into the CLI).
add_library(mannequin_render_plugin MODULE opencv_draw_plugin.cc)
target_include_directories(mannequin_render_plugin PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mannequin_render_plugin PRIVATE opencv::core opencv::imgproc)
target_compile_options(mannequin_render_plugin PRIVATE ${MANNEQUIN_WARNINGS})
install(TARGETS mannequin_render_plugin LIBRARY DESTINATION lib/mannequin)
