# Installs vaultgraph into a temporary prefix, builds examples/host against it with
# find_package(vaultgraph) and runs it. Called by ctest (tests/CMakeLists.txt).
file(REMOVE_RECURSE "${WORK_DIR}")

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

run_step("install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix")
run_step("configure host" ${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples/host" -B "${WORK_DIR}/build"
         -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release)
run_step("build host" ${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run_step("run host" "${WORK_DIR}/build/vaultgraph_host" "${SOURCE_DIR}/graphs/arithmetic.json"
         span.value 6 rise_to_span)
message(STATUS "host printed:\n${step_output}")
foreach(expected "rise_to_span = 0.25" "after span.value = 6: rise_to_span = 0.5"
                 "rise: 1 evaluation(s)" "span: 2 evaluation(s)")
  string(FIND "${step_output}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "host output lacks '${expected}'")
  endif()
endforeach()

# The C host: the C API from C, against the same installed package.
run_step("configure C host" ${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples/c-host" -B "${WORK_DIR}/c-build"
         -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release)
run_step("build C host" ${CMAKE_COMMAND} --build "${WORK_DIR}/c-build")
run_step("run C host" "${WORK_DIR}/c-build/vaultgraph_c_host" "${SOURCE_DIR}/graphs/dome.json"
         hs.network rise ld.density 25)
message(STATUS "C host printed:\n${step_output}")
foreach(expected "vaultgraph 0.1.0, 3 outputs" "hs.network:rise = 0.686346"
                 "after ld.density = 25: hs.network:rise = 0.942538"
                 "bad param: status 1, error: unknown node 'nope'" "\"evaluations\":1")
  string(FIND "${step_output}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "C host output lacks '${expected}'")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
