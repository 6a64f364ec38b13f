mannequin_library(io_landmarks DEPS mannequin::io mannequin::io_mesh mannequin::body yaml-cpp)
