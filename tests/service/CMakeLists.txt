# Integration tests of the gRPC service against a real server over loopback:
# in-process on port 0, and the swingplate-server binary as a child process.
# postgres_cluster: a throwaway PostgreSQL server for the job tests over both stores.
add_library(swingplate_service_test_support STATIC service_test_support.cc postgres_cluster.cc)
target_link_libraries(swingplate_service_test_support PUBLIC swingplate_service GTest::gtest
  PRIVATE PkgConfig::LIBPQ)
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
    sweep_size_test
    jobs_test
    server_process_test
    cpu_budget_test
    connection_age_test
    job_database_test
    job_limits_test
    job_retention_test
    damaged_rows_test
    postgres_store_test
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
# Writes bad bytes into a job database as another connection would.
target_link_libraries(service_damaged_rows_test PRIVATE SQLite::SQLite3)
# Writes a job database in the schema before owners existed.
target_link_libraries(service_auth_test PRIVATE SQLite::SQLite3)

# The axis spacing compiled twice from its source, for baseline x86-64 and, where
# the machine runs it, for x86-64-v3 with FMA contraction allowed: both must give
# the correctly rounded values (issue 11: 28 of linear(0.01, 0.2, 100) differed).
function(add_axis_spacing_test variant)  # ARGN: the variant's compile flags
  set(target service_axis_spacing_test_${variant})
  add_executable(${target} axis_spacing_test.cc ${PROJECT_SOURCE_DIR}/server/service/axis_spacing.cc)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/server)
  target_compile_options(${target} PRIVATE ${SWINGPLATE_WARNINGS} ${ARGN})
  target_link_libraries(${target} PRIVATE GTest::gtest_main)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 30 TEST_PREFIX "${variant}."
                       PROPERTIES LABELS service TIMEOUT 60)
endfunction()
add_axis_spacing_test(baseline -march=x86-64)
if(SWINGPLATE_ARCH STREQUAL "x86-64-v3")
  add_axis_spacing_test(v3 -march=x86-64-v3 -ffp-contract=fast)
endif()

# Unit tests of the service's concurrency parts on their own (the outlet over
# a real loopback call with a test service).
foreach(test worker_pool_test task_window_test stream_outlet_test)
  add_executable(service_${test} ${test}.cc)
  target_link_libraries(service_${test} PRIVATE swingplate_service GTest::gtest_main)
  target_compile_options(service_${test} PRIVATE ${SWINGPLATE_WARNINGS})
  gtest_discover_tests(service_${test} DISCOVERY_TIMEOUT 30 PROPERTIES LABELS service TIMEOUT 120)
endforeach()
