# Assimp: the peer reading of glTF files (the library itself reaches it only as a plugin);
# retarget: the animator the export tests pose (io_mesh itself reads frames, not the animator).
mannequin_test(io_mesh_tests DEPS mannequin::io_mesh mannequin::io_legacy mannequin::retarget assimp::assimp)
