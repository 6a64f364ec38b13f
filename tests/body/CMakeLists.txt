mannequin_test(body_tests DEPS mannequin::body mannequin::io_legacy mannequin::io_mesh)
