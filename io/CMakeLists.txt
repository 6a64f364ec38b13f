# io/ is the only floor that parses or prints. The root target holds what every format
# shares (line reading, number parsing, atomic writes); each family is its own target so
# that one format's work never breaks another's build.
mannequin_library(io DEPS mannequin::core Eigen3::Eigen ${CMAKE_DL_LIBS})
foreach(family yaml legacy mesh mocap model config landmarks report render batch contact)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${family}/CMakeLists.txt")
    add_subdirectory(${family})
  endif()
endforeach()
