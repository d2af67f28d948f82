# The point-to-point problem end to end; the bundled cost plugins are loaded from the build tree.
set(tasks_defs PEMO_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

# pemo_add_task_test(<name> [NO_PLUGINS] [SOURCES extra...]): <name>.cpp with the task fixtures,
# linked to pemo::tasks; it waits for the bundled plugins unless NO_PLUGINS.
function(pemo_add_task_test name)
  cmake_parse_arguments(ARG "NO_PLUGINS" "" "SOURCES" ${ARGN})
  pemo_add_gtest(${name} SOURCES ${name}.cpp task_fixtures.cpp ${ARG_SOURCES} LIBS pemo::tasks)
  target_compile_definitions(${name} PRIVATE ${tasks_defs})
  if(NOT ARG_NO_PLUGINS)
    add_dependencies(${name} pemo_cost_plugins)
  endif()
endfunction()

pemo_add_task_test(test_tasks_solve)
pemo_add_task_test(test_tasks_derivatives)
pemo_add_task_test(test_tasks_problem_file NO_PLUGINS)
pemo_add_task_test(test_tasks_costs)
pemo_add_task_test(test_tasks_refinement)
pemo_add_task_test(test_tasks_hessian)
pemo_add_task_test(test_tasks_exact_hessian SOURCES ${PROJECT_SOURCE_DIR}/tests/multibody/mb_random_model.cpp)
target_include_directories(test_tasks_exact_hessian PRIVATE ${PROJECT_SOURCE_DIR}/tests/multibody)
# A plugin without second derivatives (tests/plugins/abi_v1): the differences fallback.
# And a link cost with automatic derivatives, with and without its second ones.
target_compile_definitions(test_tasks_exact_hessian
  PRIVATE PEMO_TEST_V1_PLUGIN="$<TARGET_FILE:pemo_cost_test_abi_v1>"
          PEMO_TEST_TOOL_AUTODIFF_PLUGIN="$<TARGET_FILE:pemo_cost_test_tool_acceleration_autodiff>")
add_dependencies(test_tasks_exact_hessian pemo_cost_test_abi_v1
                 pemo_cost_test_tool_acceleration_autodiff)
pemo_add_task_test(test_tasks_warm_start)
pemo_add_task_test(test_tasks_multi_start)
pemo_add_task_test(test_tasks_paper_arm)
# The pose residual and the inverse kinematics are internal to the tasks module (tasks/src/).
pemo_add_task_test(test_tasks_pose_error)
target_include_directories(test_tasks_pose_error PRIVATE ${PROJECT_SOURCE_DIR}/tasks/src)

# The allocation counter defines malloc itself (forwarding to glibc), which takes allocations
# away from ASan while ASan's free() still gets the pointers: not under asan or fuzz.
if(NOT PEMO_SANITIZED)
  pemo_add_task_test(test_tasks_allocation
                     SOURCES ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp)
  target_include_directories(test_tasks_allocation PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
endif()

# The pieces of the NLP are internal to the tasks module (tasks/src/nlp/).
pemo_add_task_test(test_tasks_nlp_pieces)
target_include_directories(test_tasks_nlp_pieces PRIVATE ${PROJECT_SOURCE_DIR}/tasks/src)
pemo_add_task_test(test_tasks_stopped_solve)
pemo_add_task_test(test_tasks_cost_links)
target_include_directories(test_tasks_cost_links PRIVATE ${PROJECT_SOURCE_DIR}/tasks/src
                                                         ${PROJECT_SOURCE_DIR}/tests/support)
