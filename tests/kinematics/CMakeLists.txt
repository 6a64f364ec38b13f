mannequin_test(kinematics_tests DEPS mannequin::kinematics)
