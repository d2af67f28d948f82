# Plugins for the loader's error cases go to their own folder, never the real plugin folder, so
# discovery and `pemo plugins` in the build tree do not see them; they are never installed.
set(bad_dir "${CMAKE_CURRENT_BINARY_DIR}/bad")
foreach(bad abi_version struct_size no_entry null_descriptor missing_function misbehaving
            terminal_cost flipped_sign)
  pemo_add_cost_plugin(test_${bad} SOURCES bad/${bad}.cpp OUTPUT_DIRECTORY ${bad_dir} NO_INSTALL)
  list(APPEND bad_targets pemo_cost_test_${bad})
endforeach()
# A plugin of the first descriptor layout (no second derivatives), built against that header.
pemo_add_cost_plugin(test_abi_v1 SOURCES abi_v1/v1_cost.cpp OUTPUT_DIRECTORY ${bad_dir} NO_INSTALL)
# ABI 1 with the second derivatives appended: the SDK's layout before ABI 2.
pemo_add_cost_plugin(test_abi_v1_hessian SOURCES abi_v1/v1_hessian_cost.cpp
                     OUTPUT_DIRECTORY ${bad_dir} NO_INSTALL)
# ABI 2 before the link kinematics were appended, built against that header.
pemo_add_cost_plugin(test_abi_v2 SOURCES abi_v2/v2_cost.cpp OUTPUT_DIRECTORY ${bad_dir} NO_INSTALL)
list(APPEND bad_targets pemo_cost_test_abi_v1 pemo_cost_test_abi_v1_hessian pemo_cost_test_abi_v2)
# The tool-point acceleration example again, with automatic derivatives (and optionally none of
# the second ones).
pemo_add_cost_plugin(test_tool_acceleration_autodiff
                     SOURCES tool_acceleration/tool_acceleration_autodiff.cpp
                     OUTPUT_DIRECTORY ${bad_dir} NO_INSTALL)
list(APPEND bad_targets pemo_cost_test_tool_acceleration_autodiff)
# Normalized effort and power with hand-written derivatives, beside the example's automatic ones.
pemo_add_cost_plugin(test_effort_power_hand SOURCES effort_power/effort_power_hand.cpp
                     OUTPUT_DIRECTORY ${bad_dir} NO_INSTALL)
# The example's automatic-derivative twin, built from examples/plugins as it ships.
pemo_add_cost_plugin(effort_power
                     SOURCES ${PROJECT_SOURCE_DIR}/examples/plugins/effort_power/effort_power.cpp
                     OUTPUT_DIRECTORY ${bad_dir} NO_INSTALL)
list(APPEND bad_targets pemo_cost_test_effort_power_hand pemo_cost_effort_power)
# Has the plugin file name, but is text: the dynamic loader must reject it.
file(WRITE "${bad_dir}/pemo_cost_test_not_a_library.so" "this is not a shared object\n")

set(plugin_defs
  PEMO_TEST_BAD_PLUGIN_DIR="${bad_dir}"
  PEMO_TEST_PLUGIN_DIR="${PEMO_BUILD_PLUGIN_DIR}")

pemo_add_gtest(test_plugin_loader SOURCES test_plugin_loader.cpp LIBS pemo::tasks pemo::core)
target_compile_definitions(test_plugin_loader PRIVATE ${plugin_defs})
add_dependencies(test_plugin_loader ${bad_targets} pemo_cost_plugins)

pemo_add_gtest(test_plugin_costs SOURCES test_plugin_costs.cpp test_plugin_model_info.cpp
               test_plugin_check.cpp test_plugin_parameters.cpp test_plugin_autodiff.cpp
               test_plugin_links.cpp
               LIBS pemo::tasks pemo::multibody)
target_compile_definitions(test_plugin_costs PRIVATE ${plugin_defs})
add_dependencies(test_plugin_costs pemo_cost_plugins ${bad_targets})

pemo_add_gtest(test_plugin_discovery SOURCES test_plugin_discovery.cpp LIBS pemo::tasks)
target_compile_definitions(test_plugin_discovery PRIVATE ${plugin_defs})
add_dependencies(test_plugin_discovery ${bad_targets} pemo_cost_plugins)

# `pemo plugins` run as a user would, with the CLI tests' command runner.
if(TARGET pemo)
  pemo_add_gtest(test_plugin_cli SOURCES test_plugin_cli.cpp
                 ${PROJECT_SOURCE_DIR}/tests/apps/run_command.cpp
                 LIBS pemo::core nlohmann_json::nlohmann_json)
  target_include_directories(test_plugin_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/apps)
  target_compile_definitions(test_plugin_cli PRIVATE ${plugin_defs}
                             PEMO_EXECUTABLE="$<TARGET_FILE:pemo>")
  add_dependencies(test_plugin_cli pemo ${bad_targets} pemo_cost_plugins)
endif()

# The out-of-tree example, built against the installed package (the consumer tests' install
# fixture) and then loaded and evaluated by pemo's loader.
# tests/consumer/ comes later in tests/CMakeLists.txt, so its prefix variable is not set yet;
# the fixture itself is resolved by ctest at run time.
if(EXISTS "${PROJECT_SOURCE_DIR}/tests/consumer/CMakeLists.txt")
  # The hand cost asks for the kinematics of a point on the arm's forearm.
  set(tool_acceleration_parameters "-DPARAMETERS={link: forearm, offset: [0, 0, -0.3]}")
  foreach(example min_effort effort_power tool_acceleration)
    add_test(NAME plugins.example_build_${example}
             COMMAND ${CMAKE_COMMAND}
                     -DPREFIX=${PROJECT_BINARY_DIR}/test-install
                     -DNAME=${example}
                     ${${example}_parameters}
                     -DSOURCE=${PROJECT_SOURCE_DIR}/examples/plugins/${example}
                     -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/${example}-build
                     -DGENERATOR=${CMAKE_GENERATOR}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/build_example.cmake)
    set_tests_properties(plugins.example_build_${example} PROPERTIES
                         FIXTURES_REQUIRED pemo_installed FIXTURES_SETUP plugin_example_${example})
  endforeach()

  add_executable(plugin_example_check example_check.cpp)
  target_link_libraries(plugin_example_check PRIVATE pemo::tasks)
  set_target_properties(plugin_example_check PROPERTIES
                        RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  pemo_set_warnings(plugin_example_check)
  add_test(NAME plugins.example_load
           COMMAND plugin_example_check
                   "${CMAKE_CURRENT_BINARY_DIR}/min_effort-build/prefix/lib/pemo/plugins/pemo_cost_min_effort.so")
  set_tests_properties(plugins.example_load PROPERTIES
                       FIXTURES_REQUIRED plugin_example_min_effort PASS_REGULAR_EXPRESSION "min_effort ok")
endif()
