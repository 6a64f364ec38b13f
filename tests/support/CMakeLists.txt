add_library(test_support STATIC test_support.cc)
target_include_directories(test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(test_support PUBLIC GTest::gtest Eigen3::Eigen)
target_compile_definitions(test_support PUBLIC MANNEQUIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
