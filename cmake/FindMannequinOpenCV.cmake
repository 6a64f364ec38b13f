# Finds only the OpenCV modules the project uses (core, imgproc, imgcodecs, videoio).
# Debian ships OpenCVConfig.cmake only in libopencv-dev, which pulls every module;
# the per-module -dev packages ship headers and libraries, which is all we need.
find_path(MANNEQUIN_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(module core imgproc imgcodecs videoio)
  find_library(MANNEQUIN_OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
  if(NOT TARGET opencv::${module})
    add_library(opencv::${module} SHARED IMPORTED)
    set_target_properties(opencv::${module} PROPERTIES
      IMPORTED_LOCATION "${MANNEQUIN_OPENCV_${module}_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${MANNEQUIN_OPENCV_INCLUDE_DIR}")
  endif()
endforeach()
