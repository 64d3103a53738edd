# Client text quoted in error messages, bounded; PEM shape checks (no dependencies).
add_library(swingplate_text STATIC excerpt.cc pem.cc)
target_include_directories(swingplate_text PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/common>
                                              $<INSTALL_INTERFACE:include/swingplate>)
target_compile_options(swingplate_text PRIVATE ${SWINGPLATE_WARNINGS})
