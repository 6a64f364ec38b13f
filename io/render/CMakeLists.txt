mannequin_library(io_render DEPS mannequin::io mannequin::io_mesh mannequin::body mannequin::retarget opencv::core opencv::imgproc opencv::imgcodecs opencv::videoio nlohmann_json::nlohmann_json)
