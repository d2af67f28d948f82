# One pemo_add_benchmark() per module; Google Benchmark is optional at configure time.
if(NOT TARGET benchmark::benchmark)
  message(STATUS "Google Benchmark not found: benchmarks disabled")
  return()
endif()
