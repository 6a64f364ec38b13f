add_library(test_support STATIC test_support.cc)
target_include_directories(test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(test_support PUBLIC GTest::gtest Eigen3::Eigen)
target_compile_definitions(test_support PUBLIC MANNEQUIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(MANNEQUIN_PRECOMPILED_HEADERS)
  # The third-party headers most test files include, parsed once for every test executable
  # (mannequin_test reuses this header): test_support is compiled with the tests' own flags and
  # links gmock, so that the header is valid for each of them (GCC's -Winvalid-pch says if not).
  target_link_libraries(test_support PUBLIC GTest::gmock nlohmann_json::nlohmann_json)
  target_compile_options(test_support PRIVATE ${MANNEQUIN_WARNINGS} ${MANNEQUIN_WIRING_OPTIMIZATION})
  target_precompile_headers(test_support PRIVATE
    <gmock/gmock.h> <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry> <nlohmann/json.hpp>
    <algorithm> <array> <cmath> <filesystem> <fstream> <map> <numbers> <random> <set> <sstream>
    <string> <vector>)
endif()
