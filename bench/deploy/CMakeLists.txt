# Scale-out benchmark (not a test): sweep throughput with 1, 2 and 3 local
# server processes behind the client's round robin; scenarios/s and ratio.
# Run: cmake --build BUILD --target bench_deploy_sweep_throughput
if(NOT TARGET swingplate-server OR NOT TARGET swingplate)
  return()
endif()
add_custom_target(bench_deploy_sweep_throughput
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
          ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_throughput.py
          --server $<TARGET_FILE:swingplate-server> --client $<TARGET_FILE:swingplate>
  DEPENDS swingplate-server swingplate
  USES_TERMINAL
  COMMENT "Sweep throughput over 1, 2, 3 server processes")
