# Command-line client tests: the `swingplate` binary against a real
# swingplate-server (started on a free port by conftest.py, via the Python
# package's LocalServer), driven by pytest: run, sweep with CSV output, jobs
# lifecycle, reproduce vs the local tool, usage errors and exit codes.
# Unit tests of the CLI library's parts (GoogleTest).
if(TARGET swingplate_cli)
  add_executable(client_cli_test progress_bar_test.cc)
  target_link_libraries(client_cli_test PRIVATE swingplate_cli GTest::gtest_main)
  target_compile_options(client_cli_test PRIVATE ${SWINGPLATE_WARNINGS})
  gtest_discover_tests(client_cli_test DISCOVERY_TIMEOUT 60)
endif()
get_property(package_dir GLOBAL PROPERTY SWINGPLATE_PYTHON_PACKAGE_DIR)
if(NOT package_dir OR NOT TARGET swingplate-server OR NOT TARGET swingplate)
  message(STATUS "tests/client: needs swingplate, swingplate-server and the Python package; skipped")
  return()
endif()
set(env
  PYTHONPATH=${package_dir}/src:${PROJECT_SOURCE_DIR}/tests/pytest_support
  PYTHONDONTWRITEBYTECODE=1
  SWINGPLATE_SERVER=$<TARGET_FILE:swingplate-server>
  SWINGPLATE_CLI=$<TARGET_FILE:swingplate>)
if(TARGET swingplate-reproduce)
  list(APPEND env SWINGPLATE_REPRODUCE=$<TARGET_FILE:swingplate-reproduce>)
endif()
if(TARGET swingplate-solve)
  list(APPEND env SWINGPLATE_SOLVE=$<TARGET_FILE:swingplate-solve>)
endif()
foreach(suite run_and_sweep jobs errors reproduce tls auth conventions)
  add_test(NAME client.${suite}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_${suite}.py)
  set_tests_properties(client.${suite} PROPERTIES ENVIRONMENT "${env}" TIMEOUT 180)
endforeach()
