mannequin_library(io_model DEPS mannequin::io mannequin::kinematics mannequin::body yaml-cpp)
