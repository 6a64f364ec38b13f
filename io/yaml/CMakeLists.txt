mannequin_library(io_yaml DEPS mannequin::io Eigen3::Eigen yaml-cpp)
