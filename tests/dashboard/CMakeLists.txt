# The browser dashboard (client/dashboard), pytest under Debian's Python (Python3_EXECUTABLE, /usr/bin/python3)
# against a real swingplate-server and a real swingplate-dashboard gateway:
#   dashboard.gateway  the HTTP API over raw sockets: SSE framing, the
#                      decimation rule, a slow browser's bounded memory, a
#                      closed connection cancelling the call, bad requests
#                      answered 400 naming the field, tokens, CSV
#   dashboard.browser  the page in Debian's headless Chromium (selenium)
get_property(package_dir GLOBAL PROPERTY SWINGPLATE_PYTHON_PACKAGE_DIR)
if(NOT package_dir OR NOT TARGET swingplate-server OR NOT TARGET swingplate-dashboard)
  message(STATUS "tests/dashboard: needs swingplate-dashboard, swingplate-server and the Python package; skipped")
  return()
endif()
set(env
  PYTHONPATH=${package_dir}/src:${CMAKE_CURRENT_SOURCE_DIR}
  PYTHONDONTWRITEBYTECODE=1
  SWINGPLATE_SERVER=$<TARGET_FILE:swingplate-server>
  SWINGPLATE_DASHBOARD=$<TARGET_FILE:swingplate-dashboard>)
foreach(suite gateway browser)
  add_test(NAME dashboard.${suite}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py)
  set_tests_properties(dashboard.${suite} PROPERTIES ENVIRONMENT "${env}" TIMEOUT 300)
endforeach()
