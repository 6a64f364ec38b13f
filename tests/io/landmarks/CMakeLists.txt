mannequin_test(io_landmarks_tests DEPS mannequin::io_landmarks mannequin::io_legacy mannequin::io_mesh)
