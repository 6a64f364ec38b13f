# One benchmark binary for the whole project; each file adds its benchmarks with baselines
# (bench/baselines.h), and main.cc prints every ratio of the run at the end.
file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cc")
if(sources)
  add_executable(mannequin_bench ${sources})
  target_compile_options(mannequin_bench PRIVATE ${MANNEQUIN_WARNINGS})
  target_include_directories(mannequin_bench PRIVATE ${PROJECT_SOURCE_DIR})
  # cli_bench.cc runs the built CLI; its baseline preloads the OpenCV modules it used to link.
  add_dependencies(mannequin_bench mannequin)
  target_compile_definitions(mannequin_bench PRIVATE MANNEQUIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MANNEQUIN_BIN="$<TARGET_FILE:mannequin>"
    MANNEQUIN_OPENCV_IMGCODECS="${MANNEQUIN_OPENCV_imgcodecs_LIBRARY}"
    MANNEQUIN_OPENCV_VIDEOIO="${MANNEQUIN_OPENCV_videoio_LIBRARY}")
  foreach(lib body kinematics calib retarget io io_legacy io_mesh io_mocap io_model io_config io_landmarks io_report io_render io_batch io_contact batch)
    if(TARGET ${lib})
      target_link_libraries(mannequin_bench PRIVATE mannequin::${lib})
    endif()
  endforeach()
  # Orocos KDL is the FK baseline the DH benchmark compares against (bench and tests only).
  find_package(orocos_kdl REQUIRED)
  target_include_directories(mannequin_bench PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(mannequin_bench PRIVATE ${orocos_kdl_LIBRARIES})
  target_link_libraries(mannequin_bench PRIVATE benchmark::benchmark opencv::imgcodecs opencv::imgproc opencv::core)
endif()
