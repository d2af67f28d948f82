# cmake -P script: every installed header that includes an Eigen header also includes pemo's
# Eigen guard (pemo/core/eigen_abi.hpp), so no public entry point skips the check. The cost
# plugin SDK is the exception: plugins see pemo through plain C structs only.
cmake_policy(VERSION 3.22)
file(GLOB_RECURSE headers RELATIVE "${PREFIX}/include" "${PREFIX}/include/pemo/*.hpp")
set(exempt pemo/tasks/cost_sdk.hpp pemo/tasks/cost_sdk_links.hpp pemo/tasks/cost_autodiff.hpp
           pemo/core/eigen_abi.hpp)
set(guarded 0)
foreach(header IN LISTS headers)
  if(header IN_LIST exempt)
    continue()
  endif()
  file(READ "${PREFIX}/include/${header}" text)
  if(text MATCHES "#include <Eigen/")
    if(NOT text MATCHES "#include \"pemo/core/eigen_abi.hpp\"")
      message(FATAL_ERROR "${header} includes Eigen but not pemo/core/eigen_abi.hpp")
    endif()
    math(EXPR guarded "${guarded} + 1")
  endif()
endforeach()
if(guarded EQUAL 0)
  message(FATAL_ERROR "no installed header under ${PREFIX}/include/pemo includes Eigen")
endif()
message(STATUS "${guarded} installed headers include Eigen, all with pemo's Eigen guard")
