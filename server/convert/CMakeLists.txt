# The converter: API messages (swingplate.v1) <-> solver structs, field paths,
# and the model information derived from them. The only layer that knows both.
add_library(swingplate_convert STATIC
  angles.cc
  field_paths.cc
  field_reflection.cc
  json_conversion.cc
  message_rules.cc
  model_info.cc
  parameter_specs.cc
  scenario_conversion.cc
  summary_conversion.cc
)
target_include_directories(swingplate_convert PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(swingplate_convert PUBLIC swingplate_solver swingplate_proto swingplate_text)
target_compile_options(swingplate_convert PRIVATE ${SWINGPLATE_WARNINGS})
target_compile_definitions(swingplate_convert PRIVATE SWINGPLATE_VERSION="${PROJECT_VERSION}")
