# The paper's reported figures recomputed by the solver (pure C++): used by the
# `swingplate-reproduce` tool, its tests and the benchmark.
add_library(swingplate_reproduction STATIC paper_figures.cc figure_report.cc)
target_include_directories(swingplate_reproduction PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(swingplate_reproduction PUBLIC swingplate_solver Threads::Threads)
target_compile_options(swingplate_reproduction PRIVATE ${SWINGPLATE_WARNINGS})
