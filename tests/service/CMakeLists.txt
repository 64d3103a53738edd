# Integration tests of the gRPC service against a real server over loopback:
# in-process on port 0, and the swingplate-server binary as a child process.
add_library(swingplate_service_test_support STATIC service_test_support.cc)
target_link_libraries(swingplate_service_test_support PUBLIC swingplate_service GTest::gtest)
target_compile_definitions(swingplate_service_test_support
  PRIVATE SWINGPLATE_SERVER_BINARY="$<TARGET_FILE:swingplate-server>")
target_compile_options(swingplate_service_test_support PRIVATE ${SWINGPLATE_WARNINGS})
add_dependencies(swingplate_service_test_support swingplate-server)

foreach(test
    simulate_stream_test
    simulate_flush_test
    slow_reader_test
    errors_and_limits_test
    cancel_and_concurrency_test
    sweep_test
    jobs_test
    server_process_test
    cpu_budget_test
    connection_age_test
    job_database_test
    job_limits_test
    health_reflection_test
    call_guard_test
    evaluate_cost_test
    bounded_errors_test
    auth_test)
  add_executable(service_${test} ${test}.cc)
  target_link_libraries(service_${test} PRIVATE swingplate_service_test_support GTest::gtest_main)
  target_compile_options(service_${test} PRIVATE ${SWINGPLATE_WARNINGS})
  gtest_discover_tests(service_${test} DISCOVERY_TIMEOUT 30 PROPERTIES LABELS service TIMEOUT 120)
endforeach()

# Unit tests of the service's concurrency parts on their own (the outlet over
# a real loopback call with a test service).
foreach(test worker_pool_test task_window_test stream_outlet_test)
  add_executable(service_${test} ${test}.cc)
  target_link_libraries(service_${test} PRIVATE swingplate_service GTest::gtest_main)
  target_compile_options(service_${test} PRIVATE ${SWINGPLATE_WARNINGS})
  gtest_discover_tests(service_${test} DISCOVERY_TIMEOUT 30 PROPERTIES LABELS service TIMEOUT 120)
endforeach()
# Writes a job database in the schema before owners existed.
target_link_libraries(service_auth_test PRIVATE SQLite::SQLite3)
