# Benchmarks are not part of `all`; `make bench` builds this target and runs what it holds.
add_custom_target(benchmarks)

# Helpers every suite may use (central_differences.hpp, the allocation counter's header).
include_directories(${CMAKE_CURRENT_SOURCE_DIR}/support)

foreach(suite core multibody spline solvers tasks plugins apps hostile consumer bench fuzz sanitizers
              docs)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt")
    add_subdirectory(${suite})
  endif()
endforeach()
