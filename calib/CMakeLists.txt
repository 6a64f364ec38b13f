mannequin_library(calib DEPS mannequin::body mannequin::kinematics Ceres::ceres)
