# A project outside cavern that uses only the installed package (tests/install runs it).
cmake_minimum_required(VERSION 3.25)
project(cavern_outside_app LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(cavern 0.1 REQUIRED)
add_executable(outside_app outside_app.cpp)
target_link_libraries(outside_app PRIVATE cavern::engine)
