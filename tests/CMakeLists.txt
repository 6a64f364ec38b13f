add_subdirectory(support)
foreach(folder body kinematics calib retarget io app package)
  add_subdirectory(${folder})
endforeach()
