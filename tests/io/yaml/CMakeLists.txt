mannequin_test(io_yaml_tests DEPS mannequin::io_yaml)
