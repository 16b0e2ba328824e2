cmake_minimum_required(VERSION 3.20)
project(flightpath VERSION 0.1.0 LANGUAGES CXX)

# Options default on only when flightpath is the top-level project, so that a parent project
# that adds us with add_subdirectory() does not build our tests.
set(_fp_top OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(_fp_top ON)
endif()
option(FLIGHTPATH_BUILD_TESTS "Build the GoogleTest suites" ${_fp_top})
option(FLIGHTPATH_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${_fp_top})
option(FLIGHTPATH_BUILD_TOOL "Build the flightpath command-line tool" ON)
option(FLIGHTPATH_WERROR "Treat warnings as errors" OFF)
option(FLIGHTPATH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FLIGHTPATH_FUZZ "Build the libFuzzer targets (clang)" OFF)
option(BUILD_SHARED_LIBS "Build shared libraries" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(cmake/FlightpathWarnings.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres 2.0 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

# ---- flightpath::runtime: evaluation only (Eigen) -------------------------------------------
add_library(flightpath_runtime
  src/arc_length.cpp
  src/bezier_curve.cpp
  src/cubic_segment.cpp
  src/bezier_surface.cpp
  src/closest_point.cpp
  src/path.cpp
  src/sampling.cpp)
add_library(flightpath::runtime ALIAS flightpath_runtime)
set_target_properties(flightpath_runtime PROPERTIES EXPORT_NAME runtime OUTPUT_NAME flightpath_runtime
  POSITION_INDEPENDENT_CODE ON)
target_compile_features(flightpath_runtime PUBLIC cxx_std_17)
target_include_directories(flightpath_runtime PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(flightpath_runtime PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flightpath_runtime PUBLIC Eigen3::Eigen)
flightpath_set_warnings(flightpath_runtime)

# ---- flightpath::flightpath: builders and I/O (Ceres, nlohmann_json private) -----------------
add_library(flightpath_flightpath
  src/error.cpp
  src/arc_length_build.cpp
  src/document.cpp
  src/frames.cpp
  src/plan.cpp
  src/quality.cpp
  src/schema.cpp
  src/tangents.cpp
  src/timeline.cpp
  src/io/baked_path.cpp
  src/io/block_writer.cpp
  src/io/csv_writer.cpp
  src/io/gltf_writer.cpp
  src/io/json_writer.cpp
  src/io/svg_writer.cpp
  src/io/mesh_writers.cpp)
add_library(flightpath::flightpath ALIAS flightpath_flightpath)
set_target_properties(flightpath_flightpath PROPERTIES EXPORT_NAME flightpath OUTPUT_NAME flightpath
  POSITION_INDEPENDENT_CODE ON)
target_include_directories(flightpath_flightpath PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flightpath_flightpath
  PUBLIC flightpath_runtime
  PRIVATE Ceres::ceres nlohmann_json::nlohmann_json Threads::Threads)
flightpath_set_warnings(flightpath_flightpath)

# ---- the command-line tool ------------------------------------------------------------------
if(FLIGHTPATH_BUILD_TOOL)
  find_package(CLI11 2.0 REQUIRED)
  # The CLI lives in a library so that the tests can call run_cli() in-process.
  add_library(flightpath_cli STATIC tools/flightpath/cli.cpp)
  target_include_directories(flightpath_cli PUBLIC ${PROJECT_SOURCE_DIR}/tools/flightpath)
  target_link_libraries(flightpath_cli PUBLIC flightpath_flightpath PRIVATE CLI11::CLI11)
  target_compile_definitions(flightpath_cli PRIVATE FLIGHTPATH_VERSION="${PROJECT_VERSION}")
  flightpath_set_warnings(flightpath_cli)
  add_executable(flightpath_tool tools/flightpath/main.cpp)
  set_target_properties(flightpath_tool PROPERTIES OUTPUT_NAME flightpath
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  target_link_libraries(flightpath_tool PRIVATE flightpath_cli)
  flightpath_set_warnings(flightpath_tool)
  install(TARGETS flightpath_tool RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# ---- install and package export -------------------------------------------------------------
include(CMakePackageConfigHelpers)
install(TARGETS flightpath_runtime flightpath_flightpath EXPORT flightpathTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/flightpath DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(_fp_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/flightpath)
install(EXPORT flightpathTargets NAMESPACE flightpath:: DESTINATION ${_fp_cmake_dir})
configure_package_config_file(cmake/flightpathConfig.cmake.in
  ${PROJECT_BINARY_DIR}/flightpathConfig.cmake INSTALL_DESTINATION ${_fp_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/flightpathConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/flightpathConfig.cmake
  ${PROJECT_BINARY_DIR}/flightpathConfigVersion.cmake DESTINATION ${_fp_cmake_dir})

if(FLIGHTPATH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FLIGHTPATH_FUZZ)
  # The libraries get the sanitizers (not the fuzzer's main) so that the targets see everything.
  foreach(t flightpath_runtime flightpath_flightpath)
    target_compile_options(${t} PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  endforeach()
  add_subdirectory(tests/fuzz)
endif()
if(FLIGHTPATH_BUILD_BENCHMARKS AND EXISTS ${PROJECT_SOURCE_DIR}/tests/bench/CMakeLists.txt)
  add_subdirectory(tests/bench)
endif()
