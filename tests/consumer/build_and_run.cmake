# cmake -P script: configures and builds the consumer project (app/) against an installed pemo
# with the flags pemo was built with plus EXTRA_FLAGS. Where those flags give Eigen the
# configuration pemo recorded (pemo/core/eigen_abi.hpp), the consumer must build, run and
# agree with the in-tree `pemo dynamics`; where they give another, the guard in pemo's headers
# must stop the build with a message naming each setting that differs.
#   EXPECT  match: the flags must give pemo's configuration; reject: they must not; either.
include(${CMAKE_CURRENT_LIST_DIR}/run.cmake)
file(REMOVE_RECURSE "${BINARY}")
string(STRIP "${CXX_FLAGS} ${EXTRA_FLAGS}" flags)
run("consumer configure"
    COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${BINARY} -G ${GENERATOR}
            -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_BUILD_TYPE=Release
            "-DCMAKE_CXX_FLAGS=${flags}" "-DCMAKE_EXE_LINKER_FLAGS=${EXE_LINKER_FLAGS}")

# What Eigen makes of these flags (a program without pemo's headers), and what pemo recorded.
run("eigen_config build" COMMAND ${CMAKE_COMMAND} --build ${BINARY} --target eigen_config)
run("eigen_config" COMMAND ${BINARY}/eigen_config
    OUTPUT_VARIABLE observed OUTPUT_STRIP_TRAILING_WHITESPACE)
file(STRINGS ${PREFIX}/include/pemo/core/eigen_abi.hpp defines
     REGEX "^#define PEMO_EIGEN_[A-Z_]+ [0-9]+$")
foreach(line IN LISTS defines)
  string(REGEX MATCH "^#define PEMO_EIGEN_([A-Z_]+) ([0-9]+)$" _ "${line}")
  set(pemo_${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
endforeach()
set(recorded "eigen ${pemo_WORLD_VERSION}.${pemo_MAJOR_VERSION}.${pemo_MINOR_VERSION} align ${pemo_MAX_ALIGN_BYTES} static ${pemo_MAX_STATIC_ALIGN_BYTES} malloc ${pemo_MALLOC_ALREADY_ALIGNED} index ${pemo_INDEX_BYTES} rowmajor ${pemo_ROW_MAJOR}")
message(STATUS "flags '${flags}'\n  pemo recorded: ${recorded}\n  this build:    ${observed}")
if(NOT observed MATCHES "^eigen [0-9.]+ align [0-9]+ static [0-9]+ malloc [0-9]+ index [0-9]+ rowmajor [0-9]+$"
   OR NOT recorded MATCHES "^eigen [0-9]+\\.[0-9]+\\.[0-9]+ align [0-9]+ static [0-9]+ malloc [0-9]+ index [0-9]+ rowmajor [0-9]+$")
  message(FATAL_ERROR "cannot read the two Eigen configurations")
endif()

if(observed STREQUAL recorded)
  if(EXPECT STREQUAL "reject")
    message(FATAL_ERROR "'${EXTRA_FLAGS}' was expected to change Eigen's configuration")
  endif()
  run("consumer build" COMMAND ${CMAKE_COMMAND} --build ${BINARY} --target consumer)
  # The installed example arm against the source tree's copy, and a 6-joint arm, in a state
  # where every term of the dynamics is active.
  set(arm_q "shoulder_flexion=0.3,shoulder_abduction=0.7,elbow=1.1")
  set(arm_qd "shoulder_flexion=-1.2,shoulder_abduction=0.8,elbow=2.5")
  set(arm_qdd "shoulder_flexion=3.1,shoulder_abduction=-2.2,elbow=0.9")
  set(ur5 "shoulder_pan_joint;shoulder_lift_joint;elbow_joint;wrist_1_joint;wrist_2_joint;wrist_3_joint")
  set(ur5_q "")
  set(ur5_qd "")
  set(ur5_qdd "")
  set(i 0)
  foreach(joint IN LISTS ur5)
    math(EXPR i "${i} + 1")
    list(APPEND ur5_q "${joint}=0.${i}")
    list(APPEND ur5_qd "${joint}=-1.${i}")
    list(APPEND ur5_qdd "${joint}=2.${i}")
  endforeach()
  string(REPLACE ";" "," ur5_q "${ur5_q}")
  string(REPLACE ";" "," ur5_qd "${ur5_qd}")
  string(REPLACE ";" "," ur5_qdd "${ur5_qdd}")
  set(arm_installed ${PREFIX}/share/pemo/examples/humanoid_arm/humanoid_arm.urdf)
  set(arm_source ${PEMO_SOURCE_DIR}/examples/humanoid_arm/humanoid_arm.urdf)
  set(ur5_installed ${PEMO_SOURCE_DIR}/tests/data/robots/ur5_robot.urdf)
  set(ur5_source ${ur5_installed})
  foreach(robot arm ur5)
    run("in-tree pemo dynamics ${${robot}_source}"
        COMMAND ${PEMO} dynamics ${${robot}_source} --q ${${robot}_q} --qd ${${robot}_qd}
                --qdd ${${robot}_qdd}
        OUTPUT_FILE ${BINARY}/${robot}.json)
    execute_process(COMMAND ${BINARY}/consumer ${${robot}_installed} ${BINARY}/${robot}.json
                            ${${robot}_q} ${${robot}_qd} ${${robot}_qdd}
                    OUTPUT_VARIABLE out RESULT_VARIABLE rc)
    message(STATUS "${out}")
    if(NOT rc EQUAL 0 OR NOT out MATCHES "consumer ok")
      message(FATAL_ERROR "consumer run on ${robot} failed (${rc})")
    endif()
  endforeach()
  message(STATUS "consumer with '${EXTRA_FLAGS}': built, ran and matched the in-tree results")
else()
  if(EXPECT STREQUAL "match")
    message(FATAL_ERROR "these flags give Eigen another configuration than pemo's")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${BINARY} --target consumer
                  OUTPUT_VARIABLE out ERROR_VARIABLE out RESULT_VARIABLE rc)
  if(rc EQUAL 0)
    message(FATAL_ERROR "the consumer built although Eigen's configuration differs:\n${out}")
  endif()
  # Each setting that differs is named by its own message.
  string(REPLACE " " ";" observed_list "${observed}")
  string(REPLACE " " ";" recorded_list "${recorded}")
  set(keys align static malloc)
  set(macros EIGEN_MAX_ALIGN_BYTES EIGEN_MAX_STATIC_ALIGN_BYTES EIGEN_MALLOC_ALREADY_ALIGNED)
  foreach(key macro IN ZIP_LISTS keys macros)
    list(FIND observed_list ${key} at)
    math(EXPR at "${at} + 1")
    list(GET observed_list ${at} here)
    list(GET recorded_list ${at} there)
    set(expected "pemo: Eigen ABI mismatch: this code's ${macro} is not ${there}[ ,]")
    if(out MATCHES "${expected}")
      set(found ON)
    else()
      set(found OFF)
    endif()
    if(here STREQUAL there AND found)
      message(FATAL_ERROR "the guard names ${macro}, which is the same (${here}) here:\n${out}")
    elseif(NOT here STREQUAL there AND NOT found)
      message(FATAL_ERROR "no guard message '${expected}' in the failed build:\n${out}")
    endif()
  endforeach()
  string(REGEX MATCH "#error \"pemo: Eigen ABI mismatch[^\n]*" first "${out}")
  if(NOT first)
    string(REGEX MATCH "pemo: Eigen ABI mismatch[^\n]*" first "${out}")
  endif()
  if(NOT first)
    message(FATAL_ERROR "the build failed without the guard's message:\n${out}")
  endif()
  message(STATUS "consumer with '${EXTRA_FLAGS}': rejected at compile time as documented:\n  ${first}")
endif()
