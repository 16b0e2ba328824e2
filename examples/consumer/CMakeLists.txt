# A project that uses an installed flightpath through find_package, as a user's would.
cmake_minimum_required(VERSION 3.20)
project(flightpath_consumer LANGUAGES CXX)
find_package(flightpath CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE flightpath::flightpath)
