mannequin_library(io_mesh DEPS mannequin::io mannequin::io_legacy mannequin::body mannequin::retarget TinyGLTF::TinyGLTF)
