mannequin_test(core_tests DEPS mannequin::core)
