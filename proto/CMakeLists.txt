# Generated code for the API (proto/swingplate/v1) and the google.rpc error
# details. C++ goes into ${GEN_DIR}; Python stubs into the build tree's
# python/ folder (packaged by client/python).
set(GEN_DIR ${CMAKE_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${GEN_DIR})
set(PROTO_ROOT ${CMAKE_CURRENT_SOURCE_DIR})

set(SWINGPLATE_PROTOS
  swingplate/v1/scenario.proto
  swingplate/v1/service.proto
  google/rpc/status.proto
  google/rpc/error_details.proto
)
set(SWINGPLATE_GRPC_PROTOS swingplate/v1/service.proto)

set(GEN_SRCS)
foreach(rel ${SWINGPLATE_PROTOS})
  string(REGEX REPLACE "\\.proto$" "" stem ${rel})
  set(outs ${GEN_DIR}/${stem}.pb.cc ${GEN_DIR}/${stem}.pb.h)
  set(grpc_args)
  if(rel IN_LIST SWINGPLATE_GRPC_PROTOS)
    list(APPEND outs ${GEN_DIR}/${stem}.grpc.pb.cc ${GEN_DIR}/${stem}.grpc.pb.h)
    set(grpc_args --grpc_out=${GEN_DIR} --plugin=protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>)
  endif()
  add_custom_command(
    OUTPUT ${outs}
    COMMAND protobuf::protoc --proto_path=${PROTO_ROOT} --cpp_out=${GEN_DIR} ${grpc_args} ${PROTO_ROOT}/${rel}
    DEPENDS ${PROTO_ROOT}/${rel} protobuf::protoc gRPC::grpc_cpp_plugin
    COMMENT "protoc ${rel}"
    VERBATIM)
  foreach(o ${outs})
    if(o MATCHES "\\.cc$")
      list(APPEND GEN_SRCS ${o})
    endif()
  endforeach()
endforeach()

# Messages only (protobuf, no gRPC): used by the local tools and the converter.
add_library(swingplate_proto STATIC ${GEN_SRCS})
target_include_directories(swingplate_proto SYSTEM PUBLIC ${GEN_DIR})
target_link_libraries(swingplate_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
