# The paper's figures recomputed in-process by the solver: used by the
# `swingplate-reproduce` tool, the solver tests and the benchmark.
add_library(swingplate_reproduction STATIC paper_figures.cc)
target_include_directories(swingplate_reproduction PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(swingplate_reproduction PUBLIC swingplate_solver swingplate_paper Threads::Threads)
target_compile_options(swingplate_reproduction PRIVATE ${SWINGPLATE_WARNINGS})
