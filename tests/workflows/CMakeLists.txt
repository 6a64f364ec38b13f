# The workflow floor's own tests (the commands' end-to-end runs are CLI tests in tests/app/).
# imgcodecs: the independent PNG decoder of what the workflows write.
mannequin_test(workflows_tests DEPS mannequin::workflows opencv::imgcodecs opencv::core)
