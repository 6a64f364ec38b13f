mannequin_library(io_contact DEPS mannequin::io mannequin::body mannequin::retarget)
