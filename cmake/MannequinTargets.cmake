# Files kept out of their library's unity batches (MANNEQUIN_UNITY_BUILD): each defines a
# file-local function or constant whose name another file of the library defines too, which one
# batch would turn into a redefinition or an overload. io_report stays per file: six of its
# files define Vec. scripts/unity_collisions.py lists such names (CTest runs it: a new pair
# fails UnityBuild.FileLocalNamesDiffer); give file-local helpers distinct names, or add one
# of the two files here.
set(MANNEQUIN_NO_UNITY_SOURCES
  app/ik.cc app/retarget.cc                          # PrintSummary (app/calibrate.cc)
  calib/inverse_kinematics.cc calib/link_lengths.cc  # CheckInputs, Summarise, MakeSetup, ...
  io/legacy/segment_file.cc                          # kMaxCount (control_file.cc)
  io/mesh/ply.cc io/mesh/node_rates_export.cc        # MeshOf, SizeOf, AppendFixed6
  io/mocap/trc_reader.cc                             # ReadHeader (c3d_reader.cc)
  io/render/torques_chart.cc io/render/video_plugin.cc  # Draw, Load
  retarget/retarget_feet.cc                          # AncestorsOrSelf (retarget_trunk.cc), Quantile
  workflows/segment.cc)                              # WritePicture (landmarks.cc)
set(MANNEQUIN_NO_UNITY_LIBRARIES io_report)
# GCC warns of a class whose member's type is file-local (-Wsubobject-linkage) when the class is
# in an included file, which a unity batch makes of every .cc (retarget/garment_clearance.cc's
# GarmentClearance::Part holds its PointGrid); per-file builds keep the warning.
set(MANNEQUIN_UNITY_WARNINGS $<$<CXX_COMPILER_ID:GNU>:-Wno-subobject-linkage>)

# With MANNEQUIN_UNITY_BUILD, compiles the target's files in unity batches, but for its files in
# MANNEQUIN_NO_UNITY_SOURCES. Call it from the folder that defines the target.
function(mannequin_unity_build target)
  if(NOT MANNEQUIN_UNITY_BUILD)
    return()
  endif()
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON)
  target_compile_options(${target} PRIVATE ${MANNEQUIN_UNITY_WARNINGS})
  foreach(source ${MANNEQUIN_NO_UNITY_SOURCES})
    get_filename_component(folder "${PROJECT_SOURCE_DIR}/${source}" DIRECTORY)
    if(folder STREQUAL CMAKE_CURRENT_SOURCE_DIR)
      set_source_files_properties("${PROJECT_SOURCE_DIR}/${source}" PROPERTIES
                                  SKIP_UNITY_BUILD_INCLUSION ON)
    endif()
  endforeach()
endfunction()

# One library target per source folder. Sources are every .cc directly in the folder;
# CONFIGURE_DEPENDS keeps the build correct when files are added.
function(mannequin_library name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cc")
  if(sources)
    add_library(${name} ${sources})
    target_include_directories(${name} PUBLIC
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
      $<INSTALL_INTERFACE:include/mannequin>)
    target_link_libraries(${name} PUBLIC ${ARG_DEPS})
    target_compile_options(${name} PRIVATE ${MANNEQUIN_WARNINGS})
    if(NOT name IN_LIST MANNEQUIN_NO_UNITY_LIBRARIES)
      mannequin_unity_build(${name})
    endif()
    if(MANNEQUIN_BUILD_FUZZ AND NOT name MATCHES "^io")
      # The fuzz tree (ASan + UBSan) builds the floors below io/ only because the parsers link
      # them: at -O0 they compile in two thirds of the time (with the sanitizers -O1 is no
      # faster than -O3), still checked by the sanitizers; the parsers keep the build type's
      # level, since their speed is the fuzzer's executions per second.
      target_compile_options(${name} PRIVATE -O0)
    endif()
  else()
    # Header-only (templates), e.g. kinematics.
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
      $<INSTALL_INTERFACE:include/mannequin>)
    target_link_libraries(${name} INTERFACE ${ARG_DEPS})
  endif()
  add_library(mannequin::${name} ALIAS ${name})
  mannequin_install(${name})
endfunction()

# Installs a library target into the exported package (find_package(mannequin) gives
# mannequin::<name>) with the headers of its folder under include/mannequin/<folder>/.
function(mannequin_install name)
  install(TARGETS ${name} EXPORT mannequinTargets
    ARCHIVE DESTINATION lib LIBRARY DESTINATION lib RUNTIME DESTINATION bin)
  file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  file(GLOB headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
  install(FILES ${headers} DESTINATION include/mannequin/${folder})
endfunction()

# One GoogleTest executable per test folder, registered with CTest test by test.
function(mannequin_test name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cc")
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} test_support GTest::gmock GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${MANNEQUIN_WARNINGS} ${MANNEQUIN_WIRING_OPTIMIZATION})
  if(MANNEQUIN_PRECOMPILED_HEADERS)
    # test_support owns the tests' precompiled header, compiled with the same flags.
    target_precompile_headers(${name} REUSE_FROM test_support)
  endif()
  # PRE_TEST: tests are listed when CTest runs, not after each link, so a test target does not
  # depend on the CLI that MANNEQUIN_BIN names (a broken subcommand no longer blocks building
  # the unit tests, and rebuilding one test binary does not relink the CLI).
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT
    "MANNEQUIN_BIN=$<TARGET_FILE:mannequin>")
endfunction()
