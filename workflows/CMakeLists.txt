# The workflow floor: one function per command, from a request struct to a result struct
# (workflows/README.md). It reads and writes files through io/ and decides what a command
# does; app/ binds flags to requests and prints results; batch and tests call it directly.
set(workflow_deps mannequin::calib mannequin::retarget mannequin::batch mannequin::io)
foreach(lib io_legacy io_mesh io_mocap io_model io_config io_landmarks io_report io_render io_batch io_contact)
  if(TARGET ${lib})
    list(APPEND workflow_deps mannequin::${lib})
  endif()
endforeach()
mannequin_library(workflows DEPS ${workflow_deps})
# Shipped data (joint maps, DH templates) is found beside the installed binary or in the source
# tree the binary was built from (workflows/shipped_data.h).
target_compile_definitions(workflows PRIVATE MANNEQUIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
