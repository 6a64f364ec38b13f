# CLI tests: run the built `mannequin` (MANNEQUIN_BIN) and check exit codes, messages, outputs.
set(app_test_deps mannequin::io CLI11::CLI11)
foreach(lib retarget io_legacy io_mesh io_mocap io_model io_config io_landmarks io_report io_render io_batch io_contact workflows)
  if(TARGET ${lib})
    list(APPEND app_test_deps mannequin::${lib})
  endif()
endforeach()
# imgcodecs, videoio: the independent PNG and video decoders of what the CLI writes.
mannequin_test(app_tests DEPS ${app_test_deps} opencv::imgcodecs opencv::videoio opencv::core TinyGLTF::TinyGLTF)
# The CLI tests run the built CLI (MANNEQUIN_BIN), so it must be built first.
add_dependencies(app_tests mannequin)
get_property(solver_static GLOBAL PROPERTY MANNEQUIN_CLI_SOLVER_LIBRARIES_STATIC)
if(solver_static)
  target_compile_definitions(app_tests PRIVATE MANNEQUIN_CLI_SOLVER_LIBRARIES_STATIC=1)
endif()
