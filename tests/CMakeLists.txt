add_subdirectory(support)
foreach(folder core body kinematics calib retarget io batch workflows app package)
  add_subdirectory(${folder})
endforeach()

# ctest -j starts the tests it knows to be long first, from the times it keeps in
# Testing/Temporary/CTestCostData.txt after each run. A fresh build (CI's clean clone) has no
# such file, so the longest CLI tests (the MakeHuman patches walks), declared near the end,
# started last and ran on alone while the other core idled. ctest_costs.txt seeds the file with
# the tests that took over a second (names no longer found are ignored; ctest then keeps it).
set(mannequin_ctest_costs "${PROJECT_BINARY_DIR}/Testing/Temporary/CTestCostData.txt")
if(NOT EXISTS "${mannequin_ctest_costs}")
  file(MAKE_DIRECTORY "${PROJECT_BINARY_DIR}/Testing/Temporary")
  file(COPY_FILE "${CMAKE_CURRENT_SOURCE_DIR}/ctest_costs.txt" "${mannequin_ctest_costs}")
endif()

# No file-local name twice in one library's unity batches (cmake/MannequinTargets.cmake): checked
# in every build, since only a build without a compiler launcher compiles the batches.
find_program(MANNEQUIN_PYTHON3 python3)
if(MANNEQUIN_PYTHON3)
  add_test(NAME UnityBuild.FileLocalNamesDiffer
    COMMAND ${MANNEQUIN_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/unity_collisions.py
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # Includes and links run down the floors (CONTRIBUTING.md); io/ links no Ceres (calib).
  add_test(NAME Floors.IncludesAndLinksRunDown
    COMMAND ${MANNEQUIN_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check_floors.py)
endif()
