mannequin_library(io_report DEPS mannequin::io mannequin::body nlohmann_json::nlohmann_json)
