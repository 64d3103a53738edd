# The shared error values (common/status).
add_executable(common_status_test status_test.cc)
target_link_libraries(common_status_test PRIVATE swingplate_status GTest::gtest_main)
target_compile_options(common_status_test PRIVATE ${SWINGPLATE_WARNINGS})
gtest_discover_tests(common_status_test DISCOVERY_TIMEOUT 60)
