# The Assimp plugin (io/mesh/assimp_plugin.h says why Assimp is not linked directly).
add_library(mannequin_assimp_plugin MODULE assimp_mesh_plugin.cc)
target_include_directories(mannequin_assimp_plugin PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mannequin_assimp_plugin PRIVATE assimp::assimp Eigen3::Eigen)
target_compile_options(mannequin_assimp_plugin PRIVATE ${MANNEQUIN_WARNINGS})
install(TARGETS mannequin_assimp_plugin LIBRARY DESTINATION lib/mannequin)
