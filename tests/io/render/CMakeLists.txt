mannequin_test(io_render_tests DEPS mannequin::io_render mannequin::io_legacy mannequin::io_mesh)
