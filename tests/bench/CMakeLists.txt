# One pemo_add_benchmark() per module; Google Benchmark is optional at configure time.
if(NOT TARGET benchmark::benchmark)
  message(STATUS "Google Benchmark not found: benchmarks disabled")
  return()
endif()
pemo_add_benchmark(bench_spline SOURCES bench_spline.cpp LIBS pemo::spline)
pemo_add_benchmark(bench_solvers SOURCES bench_solvers.cpp LIBS pemo::solvers)
if(TARGET pemo_multibody AND orocos_kdl_FOUND)
  pemo_add_benchmark(bench_multibody SOURCES bench_multibody.cpp
                     LIBS pemo::multibody ${orocos_kdl_LIBRARIES})
  target_include_directories(bench_multibody PRIVATE ${orocos_kdl_INCLUDE_DIRS})
endif()
