mannequin_test(calib_tests DEPS mannequin::calib mannequin::io_legacy mannequin::io_model mannequin::io_config)
