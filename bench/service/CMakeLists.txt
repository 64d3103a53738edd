# Service speed: streaming throughput, Simulate overhead, Evaluate rate, the
# Figure 4 sweep, 1 vs 2 workers. Plain timing binary (prints a table).
# Run: build/bench/service/service_benchmark
add_executable(service_benchmark service_benchmark.cc)
target_link_libraries(service_benchmark PRIVATE swingplate_service)
target_compile_options(service_benchmark PRIVATE ${SWINGPLATE_WARNINGS})
