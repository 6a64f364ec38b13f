mannequin_test(io_model_tests DEPS mannequin::io_model mannequin::io_legacy mannequin::io_mesh)
