# Python client benchmark (not a test): samples per second the client turns
# into numpy arrays from a full-resolution stream with 20 channels, and the
# Evaluate round trip per scenario. Run: cmake --build BUILD --target bench_python_client
get_property(package_dir GLOBAL PROPERTY SWINGPLATE_PYTHON_PACKAGE_DIR)
if(NOT package_dir OR NOT TARGET swingplate-server)
  return()
endif()
add_custom_target(bench_python_client
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${package_dir}/src PYTHONDONTWRITEBYTECODE=1
          ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python_client_bench.py --server $<TARGET_FILE:swingplate-server>
  DEPENDS swingplate_python swingplate-server
  USES_TERMINAL
  COMMENT "Python client benchmark")
