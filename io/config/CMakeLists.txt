mannequin_library(io_config DEPS mannequin::io mannequin::body mannequin::calib mannequin::kinematics yaml-cpp)
