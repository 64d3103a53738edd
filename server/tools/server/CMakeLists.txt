# swingplate-server: the gRPC server. CLI11 only in main.cc.
add_executable(swingplate-server main.cc)
target_link_libraries(swingplate-server PRIVATE swingplate_service CLI11::CLI11)
target_compile_options(swingplate-server PRIVATE ${SWINGPLATE_WARNINGS})
