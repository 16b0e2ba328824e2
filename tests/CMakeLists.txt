find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest executable per module, as the layout promises.
function(flightpath_test name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE flightpath_cli nlohmann_json::nlohmann_json GTest::gtest
    GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    FLIGHTPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  flightpath_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

flightpath_test(bezier_curve_test)
flightpath_test(cubic_segment_test)
flightpath_test(bezier_surface_test)
flightpath_test(path_test)
flightpath_test(arc_length_test)
flightpath_test(document_test)
flightpath_test(tangents_test)
flightpath_test(quality_test)
flightpath_test(timeline_test)
flightpath_test(frames_test)
flightpath_test(closest_point_test)
flightpath_test(baked_path_test)
flightpath_test(runtime_alloc_test)
flightpath_test(cli_test)
flightpath_test(bad_input_test)
flightpath_test(property_test)
flightpath_test(plan_test)
flightpath_test(block_writer_test)
target_include_directories(block_writer_test PRIVATE ${PROJECT_SOURCE_DIR}/src)

# Each public header compiles on its own.
file(GLOB _fp_headers RELATIVE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/include/flightpath/*.hpp)
set(_fp_header_sources)
foreach(h ${_fp_headers})
  string(MAKE_C_IDENTIFIER ${h} id)
  set(src ${CMAKE_CURRENT_BINARY_DIR}/header_${id}.cpp)
  file(WRITE ${src} "#include \"${h}\"\n#include \"${h}\"\n")
  list(APPEND _fp_header_sources ${src})
endforeach()
add_library(flightpath_header_check OBJECT ${_fp_header_sources})
target_link_libraries(flightpath_header_check PRIVATE flightpath_runtime)
flightpath_set_warnings(flightpath_header_check)

# The schema against a real validator (ajv, from tests/node; .ci/test runs npm ci there).
add_test(NAME schema_agrees_with_reader
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/schema_test.sh $<TARGET_FILE:flightpath_tool> ${PROJECT_SOURCE_DIR})

# glTF output against the Khronos glTF-Validator (npm gltf-validator, from tests/node).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME progress_on_terminal
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/progress_test.py
          $<TARGET_FILE:flightpath_tool>)
add_test(NAME gltf_validates
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gltf_test.sh $<TARGET_FILE:flightpath_tool> ${PROJECT_SOURCE_DIR})

# The fuzz targets as ordinary tests (no libFuzzer): every example, every bad document and every
# kept finding (tests/fuzz/regressions/) goes through the same checks as under the fuzzer.
foreach(target read_document_fuzz plan_fuzz)
  add_executable(${target}_replay fuzz/${target}.cpp fuzz/replay_main.cpp)
  target_link_libraries(${target}_replay PRIVATE flightpath::flightpath)
  flightpath_set_warnings(${target}_replay)
  add_test(NAME ${target}_replay
    COMMAND ${target}_replay ${PROJECT_SOURCE_DIR}/examples ${PROJECT_SOURCE_DIR}/tests/data/bad
            ${PROJECT_SOURCE_DIR}/tests/fuzz/regressions)
endforeach()
