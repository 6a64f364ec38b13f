mannequin_test(io_report_tests DEPS mannequin::io_report mannequin::io_legacy mannequin::io_mesh)
