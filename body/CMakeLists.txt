mannequin_library(body DEPS mannequin::core Eigen3::Eigen)
