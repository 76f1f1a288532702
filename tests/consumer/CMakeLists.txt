# SPDX-License-Identifier: MIT
# A project outside rime that finds the installed package and imports the umbrella module.
cmake_minimum_required(VERSION 3.28)
project(rime_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_EXTENSIONS OFF)
find_package(rime 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE rime::rime)
