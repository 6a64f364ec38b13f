add_subdirectory(support)
foreach(folder body kinematics calib retarget io app)
  add_subdirectory(${folder})
endforeach()
