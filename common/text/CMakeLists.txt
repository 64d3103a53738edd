# Client text quoted in error messages, bounded (no dependencies).
add_library(swingplate_text STATIC excerpt.cc)
target_include_directories(swingplate_text PUBLIC ${PROJECT_SOURCE_DIR}/common)
target_compile_options(swingplate_text PRIVATE ${SWINGPLATE_WARNINGS})
