mannequin_test(batch_tests DEPS mannequin::batch mannequin::io_batch)
