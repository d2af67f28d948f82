# The end-to-end CLI contract on hostile inputs (manifest.txt) and solver faults (faults/),
# through the real `pemo` binary with the CLI tests' command runner. docs/robustness.md.
if(TARGET pemo)
  pemo_add_gtest(test_hostile
    SOURCES test_hostile_inputs.cpp test_hostile_solver_faults.cpp hostile_manifest.cpp
            hostile_generators.cpp ${PROJECT_SOURCE_DIR}/tests/apps/run_command.cpp
    LIBS pemo::core nlohmann_json::nlohmann_json)
  target_include_directories(test_hostile PRIVATE ${PROJECT_SOURCE_DIR}/tests/apps)
  target_compile_definitions(test_hostile PRIVATE
    PEMO_EXECUTABLE="$<TARGET_FILE:pemo>"
    PEMO_HOSTILE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    PEMO_HOSTILE_GENERATED_DIR="${CMAKE_CURRENT_BINARY_DIR}/generated"
    # tests/plugins/CMakeLists.txt builds the broken plugins there.
    PEMO_TEST_BAD_PLUGIN_DIR="${PROJECT_BINARY_DIR}/tests/plugins/bad")
  add_dependencies(test_hostile pemo pemo_cost_plugins pemo_cost_test_abi_version
                   pemo_cost_test_struct_size pemo_cost_test_no_entry pemo_cost_test_misbehaving)
endif()
