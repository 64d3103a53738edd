# Deployment tests (no container engine needed), pytest under Debian's Python (Python3_EXECUTABLE, /usr/bin/python3):
#   deploy.dockerfile  docker/Dockerfile: build steps = the project's setup and
#                      build commands; runtime packages = the libraries the
#                      built binaries load (ldd, dpkg); user, volume, health, drain
#   deploy.manifests   every YAML under docker/ parses; Kubernetes and compose
#                      required fields and cross-references
#   deploy.entrypoint  the image's entrypoint, HEALTHCHECK, drain and Figure 4
#                      client script run for real against the built binaries
#   deploy.scale_out   three server processes behind the client's round robin:
#                      every one works, results equal one server's, a server
#                      killed mid-sweep loses no point
# Tests that need a binary skip (with the reason) when it is not built.
set(env
  PYTHONDONTWRITEBYTECODE=1
  SWINGPLATE_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  SWINGPLATE_BUILD_DIR=${CMAKE_BINARY_DIR})
if(TARGET swingplate-server)
  list(APPEND env SWINGPLATE_SERVER=$<TARGET_FILE:swingplate-server>)
endif()
if(TARGET swingplate)
  list(APPEND env SWINGPLATE_CLI=$<TARGET_FILE:swingplate>)
endif()
if(TARGET swingplate-dashboard)
  list(APPEND env SWINGPLATE_DASHBOARD=$<TARGET_FILE:swingplate-dashboard>)
endif()
foreach(suite dockerfile manifests entrypoint scale_out)
  add_test(NAME deploy.${suite}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider -rs ${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py)
  set_tests_properties(deploy.${suite} PROPERTIES ENVIRONMENT "${env}" TIMEOUT 120)
endforeach()
