mannequin_test(calib_tests DEPS mannequin::calib)
