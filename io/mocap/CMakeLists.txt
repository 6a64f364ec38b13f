mannequin_library(io_mocap DEPS mannequin::io mannequin::io_yaml mannequin::body mannequin::retarget yaml-cpp)
