# The video plugin (io/render/video_plugin.h says why videoio is not linked directly).
add_library(mannequin_video_plugin MODULE opencv_video_plugin.cc)
target_include_directories(mannequin_video_plugin PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mannequin_video_plugin PRIVATE opencv::core opencv::videoio)
target_compile_options(mannequin_video_plugin PRIVATE ${MANNEQUIN_WARNINGS})
install(TARGETS mannequin_video_plugin LIBRARY DESTINATION lib/mannequin)
