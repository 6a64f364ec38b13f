mannequin_test(io_mocap_tests DEPS mannequin::io_mocap mannequin::io_report)
add_subdirectory(bvh_reader_peer)
