# "path=value" assignments to any protobuf message (numbers, booleans, enum
# names, strings), shared by the `swingplate` client and swingplate-solve so
# that --set takes the same values in both. protobuf only (no gRPC, no solver).
add_library(swingplate_field_text STATIC field_assignment.cc)
target_include_directories(swingplate_field_text PUBLIC ${PROJECT_SOURCE_DIR}/common)
target_link_libraries(swingplate_field_text PUBLIC swingplate_status swingplate_text protobuf::libprotobuf)
target_compile_options(swingplate_field_text PRIVATE ${SWINGPLATE_WARNINGS})
