# Client text quoted in error messages, bounded; PEM shape checks (no dependencies).
add_library(swingplate_text STATIC excerpt.cc pem.cc)
target_include_directories(swingplate_text PUBLIC ${PROJECT_SOURCE_DIR}/common)
target_compile_options(swingplate_text PRIVATE ${SWINGPLATE_WARNINGS})
