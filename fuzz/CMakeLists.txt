# libFuzzer targets (clang only): fuzz/<name>_fuzzer.cc becomes fuzz_<name>, run by
# scripts/fuzz.sh from the seed corpus fuzz/corpus/<name>/.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MANNEQUIN_BUILD_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++)")
endif()
# The mocap targets link only the mocap readers, so that building them (FUZZ_TARGETS="bvh trc
# c3d") does not build every io family; the others link every io library.
set(mocap_fuzzers bvh trc c3d)
file(GLOB fuzzers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_fuzzer.cc")
foreach(source ${fuzzers})
  get_filename_component(stem ${source} NAME_WE)
  string(REGEX REPLACE "_fuzzer$" "" name ${stem})
  add_executable(fuzz_${name} ${source})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  if(name IN_LIST mocap_fuzzers)
    target_link_libraries(fuzz_${name} PRIVATE mannequin::io_mocap)
    continue()
  endif()
  foreach(lib io io_legacy io_mesh io_mocap io_model io_config io_landmarks io_report io_batch io_contact)
    if(TARGET ${lib})
      target_link_libraries(fuzz_${name} PRIVATE mannequin::${lib})
    endif()
  endforeach()
endforeach()
