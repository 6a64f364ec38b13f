mannequin_library(io_landmarks DEPS mannequin::io mannequin::io_yaml mannequin::io_mesh mannequin::body yaml-cpp nlohmann_json::nlohmann_json)
# The rig maps of data/maps/rigs/ are built in (the CLI needs no data folder to find them) and
# installed as files for users to copy and edit.
file(GLOB rig_maps CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/data/maps/rigs/*.yaml")
list(SORT rig_maps)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${rig_maps})
set(MANNEQUIN_RIG_MAP_ENTRIES "")
foreach(map ${rig_maps})
  get_filename_component(stem ${map} NAME_WE)
  file(READ ${map} text)
  string(APPEND MANNEQUIN_RIG_MAP_ENTRIES
    "    {\"${stem}\", \"data/maps/rigs/${stem}.yaml\", R\"rigmap(${text})rigmap\"},\n")
endforeach()
configure_file(rig_map_texts.cc.in "${CMAKE_CURRENT_BINARY_DIR}/rig_map_texts.cc" @ONLY)
target_sources(io_landmarks PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/rig_map_texts.cc")
install(FILES ${rig_maps} DESTINATION share/mannequin/maps/rigs)
