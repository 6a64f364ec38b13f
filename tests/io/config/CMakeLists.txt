mannequin_test(io_config_tests DEPS mannequin::io_config mannequin::io_legacy mannequin::io_mesh)
