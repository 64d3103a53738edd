# Status and Result<T>: the project's error values (no dependencies).
add_library(swingplate_status STATIC status.cc problem_list.cc)
target_include_directories(swingplate_status PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/common>
                                                $<INSTALL_INTERFACE:include/swingplate>)
target_compile_options(swingplate_status PRIVATE ${SWINGPLATE_WARNINGS})
