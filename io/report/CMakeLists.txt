mannequin_library(io_report DEPS mannequin::io mannequin::body mannequin::retarget mannequin::calib mannequin::kinematics nlohmann_json::nlohmann_json)
