mannequin_library(io_config DEPS mannequin::io mannequin::io_yaml mannequin::body mannequin::calib mannequin::kinematics yaml-cpp)
