# An engine's view of flightpath: load a binary trajectory asset written by the tool and play
# it, linking flightpath::runtime alone (Eigen only: no Ceres, no nlohmann_json).
cmake_minimum_required(VERSION 3.20)
project(flightpath_engine_playback LANGUAGES CXX)
find_package(flightpath CONFIG REQUIRED)
add_executable(engine_playback main.cpp)
target_link_libraries(engine_playback PRIVATE flightpath::runtime)
