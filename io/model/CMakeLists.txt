mannequin_library(io_model DEPS mannequin::io mannequin::io_yaml mannequin::kinematics mannequin::body yaml-cpp)
