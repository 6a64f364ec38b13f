mannequin_test(io_mesh_tests DEPS mannequin::io_mesh mannequin::io_legacy mannequin::io_mesh)
