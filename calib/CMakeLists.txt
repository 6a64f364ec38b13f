add_subdirectory(options)
mannequin_library(calib DEPS mannequin::calib_options mannequin::body mannequin::kinematics Ceres::ceres)
