mannequin_test(io_legacy_tests DEPS mannequin::io_legacy mannequin::body)
