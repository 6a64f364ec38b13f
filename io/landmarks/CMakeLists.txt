mannequin_library(io_landmarks DEPS mannequin::io mannequin::io_yaml mannequin::io_mesh mannequin::body yaml-cpp nlohmann_json::nlohmann_json)
