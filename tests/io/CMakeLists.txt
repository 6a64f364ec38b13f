# One test executable per io family, mirroring io/.
foreach(family yaml legacy mesh mocap model config landmarks report render batch contact)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${family}/CMakeLists.txt")
    add_subdirectory(${family})
  endif()
endforeach()
# The shared io target (text reading, atomic writes): tests directly in tests/io/.
mannequin_test(io_tests DEPS mannequin::io)
