# One pemo_add_benchmark() per module; Google Benchmark is optional at configure time.
if(NOT TARGET benchmark::benchmark)
  message(STATUS "Google Benchmark not found: benchmarks disabled")
  return()
endif()
pemo_add_benchmark(bench_spline SOURCES bench_spline.cpp LIBS pemo::spline)
pemo_add_benchmark(bench_solvers SOURCES bench_solvers.cpp LIBS pemo::solvers)
# pemo's LDLᵀ is internal to the solvers module; its benchmark links the module's object library.
pemo_add_benchmark(bench_ldl SOURCES bench_ldl.cpp LIBS pemo_solvers_ldl)
# Likewise the certificate's least squares, beside the refactorizing algorithm of its tests.
pemo_add_benchmark(bench_nnls SOURCES bench_nnls.cpp ../solvers/nnls_reference.cpp
                   LIBS pemo_solvers_nnls)
if(TARGET pemo_multibody AND orocos_kdl_FOUND)
  pemo_add_benchmark(bench_multibody SOURCES bench_multibody.cpp
                     LIBS pemo::multibody ${orocos_kdl_LIBRARIES})
  target_include_directories(bench_multibody PRIVATE ${orocos_kdl_INCLUDE_DIRS})
endif()
if(TARGET pemo_tasks AND TARGET pemo_cost_plugins)
  pemo_add_benchmark(bench_plugins SOURCES bench_plugins.cpp LIBS pemo::tasks)
  target_compile_definitions(bench_plugins PRIVATE PEMO_BENCH_PLUGIN_DIR="${PEMO_BUILD_PLUGIN_DIR}"
                             PEMO_BENCH_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/tests/plugins/bad"
                             PEMO_BENCH_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  add_dependencies(bench_plugins pemo_cost_plugins pemo_cost_effort_power
                   pemo_cost_test_effort_power_hand)
endif()
