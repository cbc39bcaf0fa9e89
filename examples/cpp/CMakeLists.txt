# A program of one's own against the installed sharplines (cmake --install): reads a cloud,
# finds its feature lines, prints them. Built by tests/package/ in CI.
cmake_minimum_required(VERSION 3.25)
project(sharplines_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(sharplines 0.1 REQUIRED)
add_executable(detect_lines detect_lines.cpp)
target_link_libraries(detect_lines PRIVATE sharplines::sharplines)
