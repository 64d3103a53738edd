# Installs the solver package from the build tree into a fresh prefix
# (cmake --install --component solver), builds tests/install/consumer against
# it with find_package(swingplate) and runs it: the paper's item 1 must come
# out as 21.92 % +- 0.01 (README table). Arguments: -DBUILD_DIR -DSOURCE_DIR
# -DWORK_DIR -DGENERATOR.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --component solver)
foreach(expected include/swingplate/solver/simulation.h include/swingplate/status/status.h
                 lib/cmake/swingplate/swingplateConfig.cmake)
  if(NOT EXISTS ${prefix}/${expected})
    message(FATAL_ERROR "the install lacks ${expected}")
  endif()
endforeach()
if(EXISTS ${prefix}/bin)
  message(FATAL_ERROR "--component solver installed programs too")
endif()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install/consumer -B ${WORK_DIR}/build -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer)
if(NOT output MATCHES "delta_phi1_percent ([0-9.]+)")
  message(FATAL_ERROR "unexpected output: ${output}")
endif()
set(value ${CMAKE_MATCH_1})
if(value LESS 21.91 OR value GREATER 21.93)
  message(FATAL_ERROR "Delta phi1 = ${value} %, the paper's 21.92 +- 0.01 %")
endif()
message(STATUS "consumer of the installed package: Delta phi1 = ${value} %")
file(REMOVE_RECURSE ${WORK_DIR})
