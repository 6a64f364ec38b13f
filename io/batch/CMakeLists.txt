mannequin_library(io_batch DEPS mannequin::io mannequin::io_yaml mannequin::io_report mannequin::batch yaml-cpp nlohmann_json::nlohmann_json)
