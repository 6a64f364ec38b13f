mannequin_test(io_batch_tests DEPS mannequin::io_batch mannequin::io_mesh mannequin::retarget)
