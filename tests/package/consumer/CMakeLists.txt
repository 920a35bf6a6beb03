# A project outside the armbench tree that uses the installed package only (tests/package).
cmake_minimum_required(VERSION 3.25)
project(armbench_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(armbench 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE armbench::control armbench::plant armbench::experiment)
