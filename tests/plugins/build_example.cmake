# cmake -P script: build the example plugin NAME in SOURCE as a user would, against the pemo
# installed in PREFIX, with no build type given (pemo_add_cost_plugin must optimize anyway),
# install it into BINARY/prefix, and with the installed pemo list it, check its derivatives
# and solve a problem with it (cost parameters PARAMETERS, a YAML flow mapping, if given).
file(REMOVE_RECURSE "${BINARY}")
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${BINARY} -G ${GENERATOR}
                        -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_EXPORT_COMPILE_COMMANDS=ON
                        -DCMAKE_INSTALL_PREFIX=${BINARY}/prefix
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NAME} configure failed (${rc})")
endif()
file(READ "${BINARY}/compile_commands.json" commands)
if(NOT commands MATCHES "pemo_cost_${NAME}[^\n]* -O[23s]")
  message(FATAL_ERROR "${NAME} is compiled without optimization:\n${commands}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BINARY} -j2 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NAME} build failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BINARY} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NAME} install failed (${rc})")
endif()
set(plugin "${BINARY}/prefix/lib/pemo/plugins/pemo_cost_${NAME}.so")
if(NOT EXISTS "${plugin}")
  message(FATAL_ERROR "${NAME} was not installed to ${plugin}")
endif()

set(pemo "${PREFIX}/bin/pemo")
set(arm "${PREFIX}/share/pemo/examples/humanoid_arm/humanoid_arm.urdf")
if(NOT EXISTS "${pemo}" OR NOT EXISTS "${arm}")
  message(FATAL_ERROR "no installed pemo or example arm under ${PREFIX}")
endif()
execute_process(COMMAND ${pemo} --plugin-path ${BINARY}/prefix/lib/pemo/plugins plugins
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "${NAME} +1\\.0\\.0 +ok")
  message(FATAL_ERROR "installed 'pemo plugins' does not list ${NAME} as ok (${rc}):\n${out}${err}")
endif()
# An installed pemo finds its own bundled costs in its prefix, not in the build tree.
if(NOT out MATCHES "joint_load +1\\.0\\.0 +ok +${PREFIX}/lib/pemo/plugins/pemo_cost_joint_load\\.so")
  message(FATAL_ERROR "installed 'pemo plugins' does not take joint_load from ${PREFIX}:\n${out}")
endif()
message(STATUS "${NAME} built and installed: ${plugin}")

# The newcomer's last steps (docs/plugins.md): check the derivatives, then solve a problem with
# the new cost, by path, with the installed pemo and the installed example arm. With Ipopt:
# SLSQP stalls at stationarity 1e-6 on min_effort (not_optimal after its restarts), a finding
# of pemo's optimality check.
if(DEFINED PARAMETERS)
  set(COST_PARAMETERS ", parameters: ${PARAMETERS}")
endif()
file(WRITE "${BINARY}/${NAME}.yaml" "model: {urdf: ${arm}}
trajectory: {samples: 40, final_time: 2.0}
start: {shoulder_flexion: -pi/4, shoulder_abduction: 0, elbow: 0}
goal: {shoulder_flexion: pi/4, shoulder_abduction: 0, elbow: pi/4}
cost: {plugin: ${plugin}${COST_PARAMETERS}}
solver: {backend: ipopt}
")
execute_process(COMMAND ${pemo} plugins check ${plugin} --problem ${BINARY}/${NAME}.yaml
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "dL/dtau")
  message(FATAL_ERROR "pemo plugins check ${NAME} failed (${rc}):\n${out}${err}")
endif()
execute_process(COMMAND ${pemo} --quiet solve ${BINARY}/${NAME}.yaml
                        --out ${BINARY}/${NAME}-solution
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pemo solve with ${NAME} failed (${rc}):\n${out}${err}")
endif()
file(READ "${BINARY}/${NAME}-solution/summary.json" summary)
if(NOT summary MATCHES "\"${NAME}\"")
  message(FATAL_ERROR "summary.json does not name the ${NAME} cost:\n${summary}")
endif()
message(STATUS "solved a problem with ${NAME}: ${BINARY}/${NAME}-solution")
