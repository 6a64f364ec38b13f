# The BVH reader against a peer: Assimp (Debian libassimp-dev, test-only) on the BVH files of
# Debian's assimp-testmodels. Not built where Assimp is absent.
find_package(assimp QUIET)
if(assimp_FOUND)
  mannequin_test(io_mocap_peer_tests DEPS mannequin::io_mocap assimp::assimp)
else()
  message(STATUS "Assimp not found: the BVH peer test (io_mocap_peer_tests) is not built")
endif()
