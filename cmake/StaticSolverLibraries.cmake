# Ceres's solver libraries (SuiteSparse, ATLAS's LAPACK and BLAS, glog, gflags, gfortran) linked
# into one target from Debian's static archives instead of ~17 shared libraries: every start of
# the CLI maps and relocates each shared library it links, whether the command solves or not,
# and a batch starts the CLI once per step (bench/README.md, "Issue 27: the `centroids`
# command"). The same archives' code as the shared libraries (ATLAS's liblapack.a and
# libblas.a are the alternatives' ATLAS builds), so solves are unchanged. For the CLI only: the
# test binaries keep the shared libraries (no second copy to link in CI). Falls back to the
# shared libraries, with a message, when an archive is missing.
option(MANNEQUIN_STATIC_SOLVER_LIBRARIES "Link Ceres's solver libraries into the CLI statically" ON)
function(mannequin_link_solver_libraries_statically target)
  if(NOT MANNEQUIN_STATIC_SOLVER_LIBRARIES)
    return()
  endif()
  set(archives "")
  # In link order: each archive's undefined symbols are defined by the archives after it.
  foreach(name glog gflags cholmod amd camd ccolamd colamd suitesparseconfig cxsparse lapack blas
          f77blas atlas)
    find_library(MANNEQUIN_STATIC_${name} NAMES lib${name}.a)
    if(NOT MANNEQUIN_STATIC_${name})
      message(STATUS "No lib${name}.a: ${target} links Ceres's solver libraries shared")
      return()
    endif()
    list(APPEND archives ${MANNEQUIN_STATIC_${name}})
  endforeach()
  foreach(name gfortran quadmath)  # the compiler's own archives
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=lib${name}.a
                    OUTPUT_VARIABLE path OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT IS_ABSOLUTE "${path}" OR NOT EXISTS "${path}")
      message(STATUS "No lib${name}.a: ${target} links Ceres's solver libraries shared")
      return()
    endif()
    list(APPEND archives ${path})
  endforeach()
  # Shared still: METIS (no archive in Debian), OpenMP's runtime (one per process, never two
  # static copies) and libunwind (its archive is not position independent).
  find_library(MANNEQUIN_METIS_LIBRARY NAMES metis libmetis.so.5)
  find_library(MANNEQUIN_UNWIND_LIBRARY NAMES unwind)
  # calib and Ceres::ceres named again after the project's libraries put the archives right
  # behind them on the link line, so every reference to the solver resolves to them; the
  # shared libraries Ceres's interface names come later and are dropped by --as-needed.
  target_link_options(${target} PRIVATE "LINKER:--as-needed")
  # libgcc_s before libunwind: both define _Unwind_RaiseException and the first one loaded
  # serves every C++ exception; it must stay the compiler's (libunwind is there for glog's stack
  # traces only, as it was when glog was shared).
  target_link_libraries(${target} PRIVATE mannequin::calib Ceres::ceres ${archives}
                        ${MANNEQUIN_METIS_LIBRARY} gcc_s ${MANNEQUIN_UNWIND_LIBRARY} gomp)
  # For CliStartup (tests/app/startup_test.cc), which then checks that none is linked shared.
  set_property(GLOBAL PROPERTY MANNEQUIN_CLI_SOLVER_LIBRARIES_STATIC ON)
endfunction()
