# The `swingplate` command line: a gRPC client of swingplate.v1 (it knows only
# the proto API, never the server's libraries). CLI11 is used in main.cc only;
# the commands live in small files of the `swingplate_cli` library.

# grpc.health.v1 stubs (swingplate_health_proto) come from proto/CMakeLists.txt,
# generated once from Debian's grpc-proto for the server and the clients.

# How any client of the API connects and reads errors (the --target/TLS channel
# factory and the google.rpc details decoder), without CLI11 or the commands:
# shared with client/dashboard.
add_library(swingplate_connection STATIC bearer_token.cc channel_factory.cc rpc_error.cc)
target_include_directories(swingplate_connection PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swingplate_connection PUBLIC swingplate_grpc_stubs swingplate_text gRPC::grpc++)
target_compile_options(swingplate_connection PRIVATE ${SWINGPLATE_WARNINGS})

add_library(swingplate_cli STATIC
  scenario_input.cc
  sweep_input.cc
  sweep_plan.cc
  sweep_runner.cc
  progress_bar.cc
  summary_table.cc
  summary_columns.cc
  point_writers.cc
  history_csv.cc
  run_command.cc
  sweep_command.cc
  jobs_command.cc
  paper_figures.cc
  reproduce_command.cc
  info_command.cc
  health_command.cc
)
target_include_directories(swingplate_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swingplate_cli PUBLIC swingplate_connection swingplate_field_text swingplate_grpc_stubs swingplate_health_proto swingplate_paper gRPC::grpc++
                      Threads::Threads)
target_compile_options(swingplate_cli PRIVATE ${SWINGPLATE_WARNINGS})

add_executable(swingplate main.cc)
target_link_libraries(swingplate PRIVATE swingplate_cli CLI11::CLI11)
target_compile_options(swingplate PRIVATE ${SWINGPLATE_WARNINGS})
