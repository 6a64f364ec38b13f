# Finds only the OpenCV modules the project uses (core, imgproc, imgcodecs, videoio).
# Debian ships OpenCVConfig.cmake only in libopencv-dev, which pulls every module;
# the per-module -dev packages ship headers and libraries, which is all we need.
find_path(MANNEQUIN_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
foreach(module core imgproc imgcodecs videoio)
  find_library(MANNEQUIN_OPENCV_${module}_LIBRARY opencv_${module})
  if(NOT TARGET opencv::${module})
    add_library(opencv::${module} SHARED IMPORTED)
    set_target_properties(opencv::${module} PROPERTIES
      IMPORTED_LOCATION "${MANNEQUIN_OPENCV_${module}_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${MANNEQUIN_OPENCV_INCLUDE_DIR}")
  endif()
endforeach()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(MannequinOpenCV REQUIRED_VARS MANNEQUIN_OPENCV_INCLUDE_DIR
  MANNEQUIN_OPENCV_core_LIBRARY MANNEQUIN_OPENCV_imgproc_LIBRARY
  MANNEQUIN_OPENCV_imgcodecs_LIBRARY MANNEQUIN_OPENCV_videoio_LIBRARY)
