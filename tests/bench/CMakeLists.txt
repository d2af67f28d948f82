# One pemo_add_benchmark() per module; Google Benchmark is optional at configure time.
if(NOT TARGET benchmark::benchmark)
  message(STATUS "Google Benchmark not found: benchmarks disabled")
  return()
endif()
pemo_add_benchmark(bench_spline SOURCES bench_spline.cpp LIBS pemo::spline)
pemo_add_benchmark(bench_solvers SOURCES bench_solvers.cpp LIBS pemo::solvers)
