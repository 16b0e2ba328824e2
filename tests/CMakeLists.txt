find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest executable per module, in the folder of its layer (tests/runtime/x_test.cpp
# tests include/flightpath/runtime/x.hpp).
function(flightpath_test dir name)
  add_executable(${name} ${dir}/${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE flightpath_cli nlohmann_json::nlohmann_json GTest::gtest
    GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    FLIGHTPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  flightpath_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

flightpath_test(runtime bezier_curve_test)
flightpath_test(runtime cubic_segment_test)
flightpath_test(runtime bezier_surface_test)
flightpath_test(runtime path_test)
target_include_directories(path_test PRIVATE ${PROJECT_SOURCE_DIR}/src)  # runtime/path_lines.hpp
flightpath_test(runtime arc_length_test)
flightpath_test(runtime closest_point_test)
flightpath_test(runtime runtime_alloc_test)
flightpath_test(runtime trajectory_test)
flightpath_test(runtime camera_track_test)
flightpath_test(build tangents_test)
flightpath_test(build quality_test)
flightpath_test(build timeline_test)
flightpath_test(build jerk_limited_speeds_test)
target_include_directories(jerk_limited_speeds_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
flightpath_test(build timing_limits_test)
target_include_directories(timing_limits_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
flightpath_test(build timing_random_test)
flightpath_test(build frames_test)
flightpath_test(build plan_test)
flightpath_test(build camera_build_test)
flightpath_test(build property_test)
flightpath_test(build fleet_test)
flightpath_test(build fleet_check_test)
flightpath_test(io document_test)
target_include_directories(document_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
flightpath_test(io baked_path_test)
flightpath_test(io trajectory_asset_test)
flightpath_test(io camera_asset_test)
flightpath_test(io block_writer_test)
flightpath_test(io fleet_document_test)
target_include_directories(block_writer_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
flightpath_test(tool cli_test)
flightpath_test(tool bad_input_test)
flightpath_test(tool hostile_input_test)
flightpath_test(tool check_command_test)

# Each public header compiles on its own, against its own layer only: runtime headers see Eigen
# and nothing else, build headers runtime, io headers build.
foreach(layer runtime build io)
  file(GLOB _fp_headers RELATIVE ${PROJECT_SOURCE_DIR}/include
    ${PROJECT_SOURCE_DIR}/include/flightpath/${layer}/*.hpp)
  set(_fp_header_sources)
  foreach(h ${_fp_headers})
    string(MAKE_C_IDENTIFIER ${h} id)
    set(src ${CMAKE_CURRENT_BINARY_DIR}/header_${id}.cpp)
    file(WRITE ${src} "#include \"${h}\"\n#include \"${h}\"\n")
    list(APPEND _fp_header_sources ${src})
  endforeach()
  add_library(flightpath_header_check_${layer} OBJECT ${_fp_header_sources})
  target_link_libraries(flightpath_header_check_${layer} PRIVATE flightpath_${layer})
  flightpath_set_warnings(flightpath_header_check_${layer})
endforeach()

# The layers are one-way: a runtime source that includes a build header, or a build source that
# includes an io header, must fail to compile (the include roots above make it so).
foreach(pair "runtime;build/plan.hpp" "runtime;io/writers.hpp" "build;io/document.hpp")
  list(GET pair 0 layer)
  list(GET pair 1 header)
  string(MAKE_C_IDENTIFIER ${layer}_${header} id)
  set(src ${CMAKE_CURRENT_BINARY_DIR}/layer_violation_${id}.cpp)
  file(WRITE ${src} "#include \"flightpath/${header}\"\n")
  add_library(layer_violation_${id} OBJECT EXCLUDE_FROM_ALL ${src})
  target_link_libraries(layer_violation_${id} PRIVATE flightpath_${layer})
  add_test(NAME layering_${id}_does_not_compile
    COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target layer_violation_${id})
  set_tests_properties(layering_${id}_does_not_compile PROPERTIES WILL_FAIL TRUE)
endforeach()

# The schema against a real validator (ajv, from tests/node; .ci/test runs npm ci there).
add_test(NAME schema_agrees_with_reader
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/schema_test.sh $<TARGET_FILE:flightpath_tool> ${PROJECT_SOURCE_DIR})

# glTF output against the Khronos glTF-Validator (npm gltf-validator, from tests/node).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME progress_on_terminal
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/progress_test.py
          $<TARGET_FILE:flightpath_tool>)
# examples/engine_playback, built here against flightpath::runtime alone (CI also builds it
# against the installed package), plays the tool's binary asset bit-exactly.
add_executable(engine_playback ${PROJECT_SOURCE_DIR}/examples/engine_playback/main.cpp)
target_link_libraries(engine_playback PRIVATE flightpath_runtime)
flightpath_set_warnings(engine_playback)
add_test(NAME engine_playback_matches_the_tool
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tool/engine_playback_test.py
          $<TARGET_FILE:flightpath_tool> $<TARGET_FILE:engine_playback> ${PROJECT_SOURCE_DIR})
add_test(NAME gltf_validates
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gltf_test.sh $<TARGET_FILE:flightpath_tool> ${PROJECT_SOURCE_DIR})
# The camera rig played by three.js (GLTFLoader, KHR_animation_pointer plugin, AnimationMixer).
add_test(NAME camera_gltf_plays_in_threejs
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/camera_threejs_test.sh $<TARGET_FILE:flightpath_tool> ${PROJECT_SOURCE_DIR})
# They need tests/node/node_modules (npm ci); without it they report themselves skipped.
set_tests_properties(schema_agrees_with_reader gltf_validates camera_gltf_plays_in_threejs
  PROPERTIES SKIP_RETURN_CODE 77)

# The fuzz targets as ordinary tests (no libFuzzer): every example, every bad document and every
# kept finding (tests/fuzz/regressions/) goes through the same checks as under the fuzzer.
foreach(target read_document_fuzz plan_fuzz baked_path_fuzz)
  add_executable(${target}_replay fuzz/${target}.cpp fuzz/replay_main.cpp)
  target_link_libraries(${target}_replay PRIVATE flightpath::flightpath)
  flightpath_set_warnings(${target}_replay)
  add_test(NAME ${target}_replay
    COMMAND ${target}_replay ${PROJECT_SOURCE_DIR}/examples ${PROJECT_SOURCE_DIR}/tests/data/bad
            ${PROJECT_SOURCE_DIR}/tests/fuzz/regressions ${PROJECT_SOURCE_DIR}/tests/fuzz/baked)
endforeach()
add_executable(asset_fuzz_replay fuzz/asset_fuzz.cpp fuzz/replay_main.cpp)
target_link_libraries(asset_fuzz_replay PRIVATE flightpath::runtime)
target_include_directories(asset_fuzz_replay PRIVATE ${PROJECT_SOURCE_DIR}/src)
flightpath_set_warnings(asset_fuzz_replay)
add_test(NAME asset_fuzz_replay
  COMMAND asset_fuzz_replay ${PROJECT_SOURCE_DIR}/tests/fuzz/asset_corpus
          ${PROJECT_SOURCE_DIR}/examples)

# The example show is what its generator writes (examples/show/generate_show.py).
add_test(NAME example_show_is_generated
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tool/check_show_generated.sh
    ${PROJECT_SOURCE_DIR})
add_test(NAME closed_pipe_is_an_io_error
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tool/closed_pipe_test.sh $<TARGET_FILE:flightpath_tool>
    ${PROJECT_SOURCE_DIR})
add_test(NAME fleet_gltf_validates
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tool/fleet_gltf_test.sh $<TARGET_FILE:flightpath_tool>
    ${PROJECT_SOURCE_DIR})
set_tests_properties(fleet_gltf_validates PROPERTIES SKIP_RETURN_CODE 77)
