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
