# The fuzz targets' entry points (fuzz_entry.hpp) are built in every configuration, so the
# regression test replays the committed findings through them with the normal compiler (and
# under asan); PEMO_FUZZ=ON (the `fuzz` preset, clang) wraps the same code in libFuzzer.
add_library(pemo_fuzz_entry STATIC fuzz_urdf_entry.cpp fuzz_problem_file_entry.cpp)
target_link_libraries(pemo_fuzz_entry PUBLIC pemo::multibody pemo::tasks)
target_include_directories(pemo_fuzz_entry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The problem file "lives" next to the example arm, so `urdf: humanoid_arm.urdf` resolves.
target_compile_definitions(pemo_fuzz_entry PRIVATE
  PEMO_FUZZ_PROBLEM_PATH="${PROJECT_SOURCE_DIR}/examples/humanoid_arm/fuzz_input.yaml")
pemo_set_warnings(pemo_fuzz_entry)

pemo_add_gtest(test_fuzz_regressions SOURCES test_fuzz_regressions.cpp LIBS pemo_fuzz_entry)

if(PEMO_FUZZ)
  # `make fuzz` builds this target and runs what it holds (scripts/run-fuzz.sh).
  add_custom_target(fuzzers)
  foreach(target urdf problem_file)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE pemo_fuzz_entry)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                    ${PROJECT_BINARY_DIR}/fuzz)
    pemo_set_warnings(fuzz_${target})
    add_dependencies(fuzzers fuzz_${target})
  endforeach()
endif()
