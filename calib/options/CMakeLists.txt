# The calibration options' checks, registrations and loss names (their types are declared in
# calib/*.h, which include no Ceres header): what io/config and io/report need of calib, so
# that the parsers (and their fuzz targets) neither compile nor link the Ceres problems.
mannequin_library(calib_options DEPS mannequin::body mannequin::kinematics)
