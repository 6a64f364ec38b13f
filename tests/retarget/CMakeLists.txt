mannequin_test(retarget_tests DEPS mannequin::retarget mannequin::io_legacy mannequin::io_model)
