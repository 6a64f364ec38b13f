add_subdirectory(support)
foreach(folder body kinematics calib retarget io batch app package)
  add_subdirectory(${folder})
endforeach()
