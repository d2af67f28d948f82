# cmake -P script: build examples/plugins/min_effort as a user would, against an installed pemo,
# install it into BINARY/prefix, and check that the installed `pemo plugins` lists it.
file(REMOVE_RECURSE "${BINARY}")
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${BINARY} -G ${GENERATOR}
                        -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_BUILD_TYPE=Release
                        -DCMAKE_INSTALL_PREFIX=${BINARY}/prefix
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "min_effort configure failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BINARY} -j2 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "min_effort build failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BINARY} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "min_effort install failed (${rc})")
endif()
set(plugin "${BINARY}/prefix/lib/pemo/plugins/pemo_cost_min_effort.so")
if(NOT EXISTS "${plugin}")
  message(FATAL_ERROR "min_effort was not installed to ${plugin}")
endif()

if(EXISTS "${PREFIX}/bin/pemo")
  execute_process(COMMAND ${PREFIX}/bin/pemo --plugin-path ${BINARY}/prefix/lib/pemo/plugins plugins
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "min_effort +1\\.0\\.0 +ok")
    message(FATAL_ERROR "installed 'pemo plugins' does not list min_effort as ok (${rc}):\n${out}${err}")
  endif()
  # An installed pemo finds its own bundled costs in its prefix, not in the build tree.
  if(NOT out MATCHES "joint_load +1\\.0\\.0 +ok +${PREFIX}/lib/pemo/plugins/pemo_cost_joint_load\\.so")
    message(FATAL_ERROR "installed 'pemo plugins' does not take joint_load from ${PREFIX}:\n${out}")
  endif()
endif()
message(STATUS "min_effort built and installed: ${plugin}")

# The newcomer's last step (docs/plugins.md): solve a problem with the new cost, by path, with the
# installed pemo and the installed example arm. With Ipopt: SLSQP stalls at stationarity 1e-6
# on this problem (not_optimal after its restarts), a finding of pemo's optimality check.
set(arm "${PREFIX}/share/pemo/examples/humanoid_arm/humanoid_arm.urdf")
if(EXISTS "${PREFIX}/bin/pemo" AND EXISTS "${arm}")
  file(WRITE "${BINARY}/min_effort.yaml" "model: {urdf: ${arm}}
trajectory: {samples: 40, final_time: 2.0}
start: {shoulder_flexion: -pi/4, shoulder_abduction: 0, elbow: 0}
goal: {shoulder_flexion: pi/4, shoulder_abduction: 0, elbow: pi/4}
cost: {plugin: ${plugin}}
solver: {backend: ipopt}
")
  execute_process(COMMAND ${PREFIX}/bin/pemo --quiet solve ${BINARY}/min_effort.yaml
                          --out ${BINARY}/min_effort-solution
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "pemo solve with min_effort failed (${rc}):\n${out}${err}")
  endif()
  file(READ "${BINARY}/min_effort-solution/summary.json" summary)
  if(NOT summary MATCHES "\"min_effort\"")
    message(FATAL_ERROR "summary.json does not name the min_effort cost:\n${summary}")
  endif()
  message(STATUS "solved a problem with min_effort: ${BINARY}/min_effort-solution")
else()
  message(FATAL_ERROR "no installed pemo or example arm under ${PREFIX}")
endif()
