# Solver speed (Google Benchmark). Run: build/bench/solver/solver_benchmark
add_executable(solver_benchmark solver_benchmark.cc)
target_link_libraries(solver_benchmark PRIVATE swingplate_reproduction benchmark::benchmark)
target_compile_options(solver_benchmark PRIVATE ${SWINGPLATE_WARNINGS})
