mannequin_test(io_batch_tests DEPS mannequin::io_batch)
