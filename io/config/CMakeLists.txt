mannequin_library(io_config DEPS mannequin::io mannequin::io_yaml mannequin::io_legacy mannequin::io_mocap mannequin::body mannequin::calib_options mannequin::kinematics yaml-cpp)
