mannequin_test(io_contact_tests DEPS mannequin::io_contact mannequin::io_legacy)
