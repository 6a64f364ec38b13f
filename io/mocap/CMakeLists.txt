mannequin_library(io_mocap DEPS mannequin::io mannequin::body mannequin::retarget yaml-cpp)
