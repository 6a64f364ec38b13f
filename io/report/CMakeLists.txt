mannequin_library(io_report DEPS mannequin::io mannequin::body mannequin::retarget nlohmann_json::nlohmann_json)
