# CLI tests run the built `pemo` binary as a user would. Add a cli test file with
# pemo_add_cli_test(<name> [SERIAL] SOURCES ...) (SERIAL: see pemo_add_gtest).
function(pemo_add_cli_test name)
  cmake_parse_arguments(ARG "SERIAL" "" "SOURCES;LIBS" ${ARGN})
  set(serial "")
  if(ARG_SERIAL)
    set(serial SERIAL)
  endif()
  pemo_add_gtest(${name} ${serial} SOURCES ${ARG_SOURCES} run_command.cpp LIBS ${ARG_LIBS}
                 pemo::core)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE PEMO_EXECUTABLE="$<TARGET_FILE:pemo>")
  add_dependencies(${name} pemo)
endfunction()

pemo_add_cli_test(test_cli_basics SOURCES test_cli_basics.cpp)

# Output writers of `pemo solve/paper/bench` (the tool's internal library), on synthetic data.
pemo_add_gtest(test_outputs SOURCES test_outputs.cpp LIBS pemo_app)

# `pemo solve` end to end (each paper problem x backend) and its invalid-input contract.
pemo_add_cli_test(test_cli_solve SOURCES test_cli_solve.cpp
                  LIBS pemo::multibody nlohmann_json::nlohmann_json)
add_dependencies(test_cli_solve pemo_cost_plugins)
pemo_add_cli_test(test_cli_solve_errors SOURCES test_cli_solve_errors.cpp)
add_dependencies(test_cli_solve_errors pemo_cost_plugins)

# `pemo inspect` / `pemo dynamics` ("urdf" helper).
pemo_add_cli_test(test_cli_multibody SOURCES test_cli_multibody.cpp
                  LIBS pemo::multibody nlohmann_json::nlohmann_json)

# `pemo export` / `pemo verify` end to end.
pemo_add_cli_test(test_cli_verify SOURCES test_cli_verify.cpp
                  LIBS pemo::multibody pemo::tasks nlohmann_json::nlohmann_json)
add_dependencies(test_cli_verify pemo_cost_plugins)

# animation.html in headless Chromium, `pemo animate`.
pemo_add_cli_test(test_cli_animate SOURCES test_cli_animate.cpp
                  LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli_animate pemo_cost_plugins)

# The shared record of `pemo solve`'s wall-time watchdog, in one process.
pemo_add_gtest(test_solve_watchdog SOURCES test_solve_watchdog.cpp LIBS pemo_app)

# The interpolants of `pemo verify`, from the tool's library.
pemo_add_gtest(test_piecewise_motion SOURCES test_piecewise_motion.cpp LIBS pemo_app)

# `pemo solve` under faults: failing writes, signals, concurrent runs, memory and time limits.
# Serial: the wall-time tests bound the run to the limit plus its slack (a second), which the
# suite's other solves on the same cores would eat.
pemo_add_cli_test(test_cli_result_faults SERIAL SOURCES test_cli_result_faults.cpp
                  LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_cli_result_faults pemo_cost_plugins)
if(PEMO_SANITIZED)
  target_compile_definitions(test_cli_result_faults PRIVATE PEMO_SANITIZED)
endif()

# The task-space example end to end, its targets recomputed from trajectory.csv with Orocos KDL.
pemo_add_cli_test(test_cli_task_space SOURCES test_cli_task_space.cpp
                  LIBS ${orocos_kdl_LIBRARIES} urdfdom::urdfdom_model nlohmann_json::nlohmann_json)
target_include_directories(test_cli_task_space PRIVATE ${orocos_kdl_INCLUDE_DIRS})
add_dependencies(test_cli_task_space pemo_cost_plugins)
