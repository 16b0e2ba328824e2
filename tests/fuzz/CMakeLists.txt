# libFuzzer targets (clang only): -fsanitize=fuzzer,address,undefined.
foreach(target read_document_fuzz plan_fuzz asset_fuzz baked_path_fuzz)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE flightpath_flightpath)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
target_include_directories(asset_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/src)
