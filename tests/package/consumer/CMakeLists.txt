# A tiny downstream project: builds against an installed mannequin package.
cmake_minimum_required(VERSION 3.25)
project(mannequin_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(mannequin REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE mannequin::io_legacy mannequin::body)
