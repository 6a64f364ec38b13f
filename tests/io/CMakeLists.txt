# One test executable per io family, mirroring io/.
foreach(family legacy mesh mocap model config landmarks report render batch)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${family}/CMakeLists.txt")
    add_subdirectory(${family})
  endif()
endforeach()
