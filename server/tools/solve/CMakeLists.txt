# swingplate-solve: one scenario, locally (no network). CLI11 only in main.cc.
add_executable(swingplate-solve
  main.cc
  csv_history_sink.cc
  scenario_flags.cc
)
target_link_libraries(swingplate-solve PRIVATE swingplate_convert swingplate_field_text swingplate_text CLI11::CLI11)
target_compile_options(swingplate-solve PRIVATE ${SWINGPLATE_WARNINGS})
