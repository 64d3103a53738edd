# The `swingplate` command line: a gRPC client of swingplate.v1 (it knows only
# the proto API, never the server's libraries). CLI11 is used in main.cc only;
# the commands live in small files of the `swingplate_cli` library.

# grpc.health.v1 stubs for the `health` command, generated into this target's
# own build folder (the server uses gRPC's built-in health service, so nothing
# else in a binary defines these messages).
set(HEALTH_PROTO_ROOT /usr/share/grpc-proto)
set(HEALTH_PROTO grpc/health/v1/health.proto)
set(HEALTH_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${HEALTH_GEN_DIR})
set(HEALTH_OUTS
  ${HEALTH_GEN_DIR}/grpc/health/v1/health.pb.cc ${HEALTH_GEN_DIR}/grpc/health/v1/health.pb.h
  ${HEALTH_GEN_DIR}/grpc/health/v1/health.grpc.pb.cc ${HEALTH_GEN_DIR}/grpc/health/v1/health.grpc.pb.h)
add_custom_command(
  OUTPUT ${HEALTH_OUTS}
  COMMAND protobuf::protoc --proto_path=${HEALTH_PROTO_ROOT} --cpp_out=${HEALTH_GEN_DIR}
          --grpc_out=${HEALTH_GEN_DIR} --plugin=protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>
          ${HEALTH_PROTO_ROOT}/${HEALTH_PROTO}
  DEPENDS ${HEALTH_PROTO_ROOT}/${HEALTH_PROTO} protobuf::protoc gRPC::grpc_cpp_plugin
  COMMENT "protoc ${HEALTH_PROTO} (client)"
  VERBATIM)
add_library(swingplate_health_proto STATIC
  ${HEALTH_GEN_DIR}/grpc/health/v1/health.pb.cc ${HEALTH_GEN_DIR}/grpc/health/v1/health.grpc.pb.cc)
target_include_directories(swingplate_health_proto SYSTEM PUBLIC ${HEALTH_GEN_DIR})
target_link_libraries(swingplate_health_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)

# How any client of the API connects and reads errors (the --target/TLS channel
# factory and the google.rpc details decoder), without CLI11 or the commands:
# shared with client/dashboard.
add_library(swingplate_connection STATIC channel_factory.cc rpc_error.cc)
target_include_directories(swingplate_connection PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swingplate_connection PUBLIC swingplate_proto gRPC::grpc++)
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
target_link_libraries(swingplate_cli PUBLIC swingplate_connection swingplate_proto swingplate_health_proto swingplate_paper gRPC::grpc++
                      Threads::Threads)
target_compile_options(swingplate_cli PRIVATE ${SWINGPLATE_WARNINGS})

add_executable(swingplate main.cc)
target_link_libraries(swingplate PRIVATE swingplate_cli CLI11::CLI11)
target_compile_options(swingplate PRIVATE ${SWINGPLATE_WARNINGS})
