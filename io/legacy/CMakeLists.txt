mannequin_library(io_legacy DEPS mannequin::io mannequin::body)
