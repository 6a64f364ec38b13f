mannequin_library(io_render DEPS mannequin::io mannequin::body mannequin::retarget opencv::core opencv::imgproc opencv::imgcodecs opencv::videoio nlohmann_json::nlohmann_json)
