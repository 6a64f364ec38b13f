mannequin_test(body_tests DEPS mannequin::body)
