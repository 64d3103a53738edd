# pytest suites of the Python client (client/python) against the real
# swingplate-server, started on a free loopback port by the fixtures in
# conftest.py. Each file is one ctest, so they run in parallel with ctest -j.
# The package comes from the build tree (client/python assembles it there);
# the server (and, for comparisons, the CLI and swingplate-solve) binaries are
# passed in the environment.
get_property(package_dir GLOBAL PROPERTY SWINGPLATE_PYTHON_PACKAGE_DIR)
if(NOT package_dir OR NOT TARGET swingplate-server)
  message(STATUS "tests/python: needs the Python package and swingplate-server; skipped")
  return()
endif()
set(env
  PYTHONPATH=${package_dir}/src:${PROJECT_SOURCE_DIR}/tests/pytest_support
  PYTHONDONTWRITEBYTECODE=1
  SWINGPLATE_SERVER=$<TARGET_FILE:swingplate-server>
  SWINGPLATE_PACKAGE_DIR=${package_dir})
if(TARGET swingplate)
  list(APPEND env SWINGPLATE_CLI=$<TARGET_FILE:swingplate>)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/tools/buf/node_modules/.bin/buf)
  list(APPEND env SWINGPLATE_BUF=${PROJECT_SOURCE_DIR}/tools/buf/node_modules/.bin/buf)
endif()
if(TARGET swingplate-solve)
  list(APPEND env SWINGPLATE_SOLVE=$<TARGET_FILE:swingplate-solve>)
endif()
foreach(suite calls errors streams sweeps jobs round_robin cpp_equality examples packaging local_server auth
              model_api history_layout buf_curl sensitivities)
  add_test(NAME python.${suite}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py)
  set_tests_properties(python.${suite} PROPERTIES ENVIRONMENT "${env}" TIMEOUT 180)
endforeach()
