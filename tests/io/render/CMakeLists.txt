# imgcodecs and videoio are the independent decoders of what io_render writes.
mannequin_test(io_render_tests DEPS mannequin::io_render mannequin::io_legacy mannequin::io_mesh
  opencv::imgcodecs opencv::videoio opencv::imgproc opencv::core)
