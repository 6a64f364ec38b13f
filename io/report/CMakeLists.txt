mannequin_library(io_report DEPS mannequin::io mannequin::body mannequin::retarget mannequin::calib_options mannequin::kinematics nlohmann_json::nlohmann_json)
