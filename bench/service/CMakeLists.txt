# Service speed: streaming throughput, Simulate overhead, Evaluate rate, the
# Figure 4 sweep, 1 vs 2 workers. Plain timing binary (prints a table).
# Run: build/bench/service/service_benchmark
add_executable(service_benchmark service_benchmark.cc)
target_link_libraries(service_benchmark PRIVATE swingplate_service)
# The health check (gRPC's built-in service) is the floor of any call's cost.
if(TARGET swingplate_health_proto)
  target_link_libraries(service_benchmark PRIVATE swingplate_health_proto)
  target_compile_definitions(service_benchmark PRIVATE SWINGPLATE_BENCH_HEALTH=1)
endif()
target_compile_options(service_benchmark PRIVATE ${SWINGPLATE_WARNINGS})

# Simulate's full-resolution overhead over the in-library solve (Google Benchmark).
add_executable(simulate_overhead_benchmark simulate_overhead_benchmark.cc)
target_link_libraries(simulate_overhead_benchmark PRIVATE swingplate_service benchmark::benchmark)
target_compile_options(simulate_overhead_benchmark PRIVATE ${SWINGPLATE_WARNINGS})

# The job store's cost per point, SQLite vs PostgreSQL, next to a semicycle's
# solve (Google Benchmark; starts its own PostgreSQL with the tests' cluster,
# so only with the tests built).
if(TARGET swingplate_service_test_support)
  add_executable(job_store_benchmark job_store_benchmark.cc)
  target_link_libraries(job_store_benchmark PRIVATE swingplate_service_test_support
    swingplate_reproduction benchmark::benchmark)
  target_include_directories(job_store_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/tests/service)
  target_compile_options(job_store_benchmark PRIVATE ${SWINGPLATE_WARNINGS})
endif()
