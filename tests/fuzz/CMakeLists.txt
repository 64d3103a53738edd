# libFuzzer targets (SWINGPLATE_FUZZ=ON, clang): hostile input through the
# code a request meets first. Seed corpora: corpus/<target>/. scripts/fuzz.sh
# builds and runs them (a short fixed budget in scripts/test.sh, longer by hand).
add_library(swingplate_fuzz_scenario STATIC scenario_exercise.cc)
target_include_directories(swingplate_fuzz_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swingplate_fuzz_scenario PUBLIC swingplate_convert)
target_compile_options(swingplate_fuzz_scenario PRIVATE ${SWINGPLATE_WARNINGS})

function(swingplate_fuzzer name)
  add_executable(${name} ${name}.cc)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE ${SWINGPLATE_WARNINGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()
swingplate_fuzzer(scenario_json_fuzzer swingplate_fuzz_scenario)
swingplate_fuzzer(scenario_binary_fuzzer swingplate_fuzz_scenario)
swingplate_fuzzer(sweep_plan_fuzzer swingplate_request_plan)
swingplate_fuzzer(field_paths_fuzzer swingplate_convert)
add_custom_target(swingplate_fuzzers DEPENDS
  scenario_json_fuzzer scenario_binary_fuzzer sweep_plan_fuzzer field_paths_fuzzer)
