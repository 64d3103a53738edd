# buf lint and buf breaking of proto/ (issue 11.9) with the buf CLI from npm
# (tools/buf, installed by scripts/setup.sh). Without it the test is not
# registered: run scripts/setup.sh.
set(buf ${PROJECT_SOURCE_DIR}/tools/buf/node_modules/.bin/buf)
if(NOT EXISTS ${buf})
  message(STATUS "tests/proto: needs tools/buf/node_modules (run scripts/setup.sh); skipped")
  return()
endif()
add_test(NAME proto.buf
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_buf.py)
set_tests_properties(proto.buf PROPERTIES
  ENVIRONMENT "SWINGPLATE_BUF=${buf};SWINGPLATE_PROTO_DIR=${PROJECT_SOURCE_DIR}/proto;PYTHONDONTWRITEBYTECODE=1"
  TIMEOUT 120)
