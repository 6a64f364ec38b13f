# Assimp: the peer reading of glTF files (the library itself reaches it only as a plugin).
mannequin_test(io_mesh_tests DEPS mannequin::io_mesh mannequin::io_legacy assimp::assimp)
