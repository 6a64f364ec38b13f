mannequin_test(app_tests DEPS mannequin::io)
