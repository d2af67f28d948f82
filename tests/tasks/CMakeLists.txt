# The point-to-point problem end to end; the bundled cost plugins are loaded from the build tree.
set(tasks_defs PEMO_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

pemo_add_gtest(test_tasks_solve SOURCES test_tasks_solve.cpp task_fixtures.cpp
               LIBS pemo::tasks)
target_compile_definitions(test_tasks_solve PRIVATE ${tasks_defs})
add_dependencies(test_tasks_solve pemo_cost_plugins)

pemo_add_gtest(test_tasks_derivatives SOURCES test_tasks_derivatives.cpp task_fixtures.cpp
               LIBS pemo::tasks)
target_compile_definitions(test_tasks_derivatives PRIVATE ${tasks_defs})
add_dependencies(test_tasks_derivatives pemo_cost_plugins)

pemo_add_gtest(test_tasks_problem_file SOURCES test_tasks_problem_file.cpp task_fixtures.cpp
               LIBS pemo::tasks)
target_compile_definitions(test_tasks_problem_file PRIVATE ${tasks_defs})

pemo_add_gtest(test_tasks_costs SOURCES test_tasks_costs.cpp task_fixtures.cpp LIBS pemo::tasks)
target_compile_definitions(test_tasks_costs PRIVATE ${tasks_defs})
add_dependencies(test_tasks_costs pemo_cost_plugins)

# The allocation counter defines malloc itself (forwarding to glibc), which takes allocations
# away from ASan while ASan's free() still gets the pointers: not under asan or fuzz.
if(NOT PEMO_SANITIZED)
  pemo_add_gtest(test_tasks_allocation
                 SOURCES test_tasks_allocation.cpp task_fixtures.cpp
                         ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp
                 LIBS pemo::tasks)
  target_include_directories(test_tasks_allocation PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(test_tasks_allocation PRIVATE ${tasks_defs})
  add_dependencies(test_tasks_allocation pemo_cost_plugins)
endif()

pemo_add_gtest(test_tasks_refinement SOURCES test_tasks_refinement.cpp task_fixtures.cpp
               LIBS pemo::tasks)
target_compile_definitions(test_tasks_refinement PRIVATE ${tasks_defs})
add_dependencies(test_tasks_refinement pemo_cost_plugins)

pemo_add_gtest(test_tasks_hessian SOURCES test_tasks_hessian.cpp task_fixtures.cpp
               LIBS pemo::tasks)
target_compile_definitions(test_tasks_hessian PRIVATE ${tasks_defs})
add_dependencies(test_tasks_hessian pemo_cost_plugins)

pemo_add_gtest(test_tasks_warm_start SOURCES test_tasks_warm_start.cpp task_fixtures.cpp
               LIBS pemo::tasks)
target_compile_definitions(test_tasks_warm_start PRIVATE ${tasks_defs})
add_dependencies(test_tasks_warm_start pemo_cost_plugins)
