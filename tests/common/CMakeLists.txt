# The shared error values and message helpers (common/).
add_executable(common_test status_test.cc problem_list_test.cc excerpt_test.cc pem_test.cc
               reproduction_report_test.cc)
target_link_libraries(common_test PRIVATE swingplate_status swingplate_text swingplate_paper GTest::gtest_main)
target_compile_options(common_test PRIVATE ${SWINGPLATE_WARNINGS})
gtest_discover_tests(common_test DISCOVERY_TIMEOUT 60)
