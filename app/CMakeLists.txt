# The CLI: one small file per subcommand, wiring only.
file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cc")
add_executable(mannequin ${sources})
target_compile_options(mannequin PRIVATE ${MANNEQUIN_WARNINGS} ${MANNEQUIN_WIRING_OPTIMIZATION})
target_compile_definitions(mannequin PRIVATE
  MANNEQUIN_VERSION="${PROJECT_VERSION}"
  MANNEQUIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
foreach(lib body kinematics calib retarget io io_legacy io_mesh io_mocap io_model io_config io_landmarks io_report io_render io_batch io_contact batch workflows)
  if(TARGET ${lib})
    target_link_libraries(mannequin PRIVATE mannequin::${lib})
  endif()
endforeach()
target_link_libraries(mannequin PRIVATE CLI11::CLI11)
# Wiring files that each parse CLI11 and the workflow headers again: unity batches in a clean
# build (cmake/MannequinTargets.cmake).
mannequin_unity_build(mannequin)
include(StaticSolverLibraries)
mannequin_link_solver_libraries_statically(mannequin)
install(TARGETS mannequin RUNTIME DESTINATION bin)
