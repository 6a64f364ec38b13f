mannequin_library(kinematics DEPS mannequin::core Eigen3::Eigen)
