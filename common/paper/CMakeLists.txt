# The paper's figures (docs/model.md "What the paper reports"): the cases to run, the
# rows comparing printed and computed values, and the report formats. Pure
# C++; the local tool feeds it solver results, the C++ client server results.
add_library(swingplate_paper STATIC reproduction_plan.cc reproduction_report.cc)
target_include_directories(swingplate_paper PUBLIC ${PROJECT_SOURCE_DIR}/common)
target_compile_options(swingplate_paper PRIVATE ${SWINGPLATE_WARNINGS})
