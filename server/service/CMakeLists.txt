# What checks a request before any work: the limits, the error statuses and
# the sweep plan. Apart from the service so that the fuzz targets
# (tests/fuzz) link it without the server, its threads and SQLite.
add_library(swingplate_request_plan STATIC
  axis_spacing.cc
  rpc_errors.cc
  service_limits.cc
  sweep_plan.cc
)
target_include_directories(swingplate_request_plan PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(swingplate_request_plan
  PUBLIC swingplate_convert swingplate_solver swingplate_proto swingplate_text gRPC::grpc++)
target_compile_options(swingplate_request_plan PRIVATE ${SWINGPLATE_WARNINGS})

# The gRPC service layer: handlers, worker pool, streaming, sweeps, jobs and
# their stores (SQLite, PostgreSQL). Depends on the converter (proto <-> solver) and the solver.
add_library(swingplate_service STATIC
  authenticator.cc
  call_guard.cc
  call_log.cc
  column_batch.cc
  cpu_budget.cc
  db_target.cc
  evaluate_call.cc
  evaluate_cost.cc
  file_lock.cc
  health_service.cc
  history_layout.cc
  job_cost.cc
  job_manager.cc
  job_rows.cc
  job_service.cc
  parse_failure_interceptor.cc
  point_runner.cc
  postgres_job_store.cc
  reflection_service.cc
  scenario_run.cc
  server.cc
  simulate_stream.cc
  simulation_service.cc
  sqlite_job_store.cc
  store_monitor.cc
  sweep_stream.cc
  task_window.cc
  token_file.cc
  worker_pool.cc
)
target_include_directories(swingplate_service PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(swingplate_service
  PUBLIC swingplate_request_plan swingplate_convert swingplate_solver swingplate_grpc_stubs
         swingplate_health_proto
         swingplate_reflection_proto swingplate_text swingplate_sync gRPC::grpc++ Threads::Threads
  PRIVATE swingplate_api_descriptor_set SQLite::SQLite3 PkgConfig::LIBPQ)
target_compile_options(swingplate_service PRIVATE ${SWINGPLATE_WARNINGS})
# Axis values must not depend on -march (FMA) or the compiler's contraction.
set_source_files_properties(axis_spacing.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
