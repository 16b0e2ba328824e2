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

# ---- the three layers -----------------------------------------------------------------------
# runtime (Eigen only) <- build (Ceres private) <- io (nlohmann_json private), one target each.
# In this build tree each layer sees only its own headers and those below it: every target gets
# an include root holding links to its own layer's folder only, so that a runtime source that
# includes a build or io header fails to compile (tests/layering checks it). Installed, the
# headers share one root.
function(flightpath_layer_root layer)
  set(root ${PROJECT_BINARY_DIR}/layers/${layer})
  file(MAKE_DIRECTORY ${root}/flightpath)
  if(NOT EXISTS ${root}/flightpath/${layer})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/include/flightpath/${layer} ${root}/flightpath/${layer}
      SYMBOLIC)
  endif()
endfunction()

function(flightpath_layer target layer)
  flightpath_layer_root(${layer})
  add_library(flightpath::${layer} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${layer} OUTPUT_NAME flightpath_${layer}
    POSITION_INDEPENDENT_CODE ON)
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/layers/${layer}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  flightpath_set_warnings(${target})
endfunction()

file(GLOB _fp_runtime_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/runtime/*.cpp)
file(GLOB _fp_build_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/build/*.cpp)
file(GLOB _fp_io_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/io/*.cpp)

# flightpath::runtime: what an engine links. Evaluation, trajectories and asset loading.
add_library(flightpath_runtime ${_fp_runtime_sources})
flightpath_layer(flightpath_runtime runtime)
target_link_libraries(flightpath_runtime PUBLIC Eigen3::Eigen)
# The batch loops are also compiled for AVX2 and AVX-512 and chosen at run time (lanes.hpp):
# without contraction into fused multiply-adds (which AVX-512 has) every width gives the
# baseline's bits, and without errno std::sqrt is one instruction a lane.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(flightpath_runtime PRIVATE -ffp-contract=off -fno-math-errno)
endif()

# flightpath::build: keyframes to paths, arc-length maps (Ceres), timelines, frames, plans.
add_library(flightpath_build ${_fp_build_sources})
flightpath_layer(flightpath_build build)
target_link_libraries(flightpath_build PUBLIC flightpath_runtime PRIVATE Ceres::ceres Threads::Threads)
# The quality measures' batches of curvature evaluations: std::sqrt as one instruction, without
# a branch to the library for errno (the values are the same).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(${PROJECT_SOURCE_DIR}/src/build/quality.cpp PROPERTIES
                              COMPILE_OPTIONS -fno-math-errno)
endif()

# flightpath::io: documents and their schema, writers, baked assets (nlohmann_json private).
add_library(flightpath_io ${_fp_io_sources})
flightpath_layer(flightpath_io io)
target_link_libraries(flightpath_io PUBLIC flightpath_build
  PRIVATE nlohmann_json::nlohmann_json Threads::Threads)

# flightpath::flightpath: the umbrella (all three layers and flightpath/flightpath.hpp).
set(_fp_umbrella ${PROJECT_BINARY_DIR}/layers/umbrella/flightpath)
file(MAKE_DIRECTORY ${_fp_umbrella})
if(NOT EXISTS ${_fp_umbrella}/flightpath.hpp)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/include/flightpath/flightpath.hpp
    ${_fp_umbrella}/flightpath.hpp SYMBOLIC)
endif()
add_library(flightpath_flightpath INTERFACE)
add_library(flightpath::flightpath ALIAS flightpath_flightpath)
set_target_properties(flightpath_flightpath PROPERTIES EXPORT_NAME flightpath)
target_include_directories(flightpath_flightpath INTERFACE
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/layers/umbrella>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(flightpath_flightpath INTERFACE flightpath_io)

# ---- the command-line tool ------------------------------------------------------------------
if(FLIGHTPATH_BUILD_TOOL)
  find_package(CLI11 2.0 REQUIRED)
  # The CLI lives in a library so that the tests can call run_cli() in-process.
  add_library(flightpath_cli STATIC tools/flightpath/cli.cpp tools/flightpath/output_file.cpp
    tools/flightpath/check_command.cpp)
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
install(TARGETS flightpath_runtime flightpath_build flightpath_io flightpath_flightpath EXPORT flightpathTargets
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
  foreach(t flightpath_runtime flightpath_build flightpath_io)
    target_compile_options(${t} PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  endforeach()
  add_subdirectory(tests/fuzz)
endif()
if(FLIGHTPATH_BUILD_BENCHMARKS AND EXISTS ${PROJECT_SOURCE_DIR}/tests/bench/CMakeLists.txt)
  add_subdirectory(tests/bench)
endif()
