# The converter's tests (GoogleTest) and the swingplate-solve CLI tests
# (a Python script driving the real binary).
add_executable(convert_test
  field_paths_test.cc
  model_info_test.cc
  preset_resolution_test.cc
  round_trip_test.cc
  scenario_test_support.cc
  scenario_validation_test.cc
  summary_conversion_test.cc
)
target_link_libraries(convert_test PRIVATE swingplate_convert GTest::gtest_main)
target_compile_options(convert_test PRIVATE ${SWINGPLATE_WARNINGS})
gtest_discover_tests(convert_test TEST_PREFIX "convert." DISCOVERY_TIMEOUT 30)

if(TARGET swingplate-solve)
  foreach(mode summary flags_override history invalid run_status friction_rest)
    add_test(NAME convert.solve_cli.${mode}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/solve_cli_test.py
                     $<TARGET_FILE:swingplate-solve> ${mode} ${CMAKE_CURRENT_BINARY_DIR}/solve_cli_${mode})
    set_tests_properties(convert.solve_cli.${mode} PROPERTIES TIMEOUT 60)
  endforeach()
endif()
