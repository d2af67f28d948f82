cmake_minimum_required(VERSION 3.22)
project(pemo VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Projection-equation motion optimizer for robot arms")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(PEMO_WERROR "Treat warnings in pemo's own code as errors" OFF)
option(PEMO_BUILD_TESTS "Build the test suite" ON)
option(BUILD_SHARED_LIBS "Build pemo's libraries as shared objects" ON)
option(PEMO_FUZZ "Instrument every target for libFuzzer, ASan and UBSan and build tests/fuzz (clang)"
       OFF)

# Rebuilds of an unchanged tree (CI runs on the same machine as the developer) come from the cache.
find_program(PEMO_CCACHE ccache)
if(PEMO_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${PEMO_CCACHE})
endif()

if(PEMO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PEMO_FUZZ=ON needs clang (libFuzzer); use `cmake --preset fuzz`")
  endif()
  # Coverage feedback and the sanitizers in the libraries too, not only in the fuzz targets:
  # the code under test is there. The fuzz executables add -fsanitize=fuzzer (libFuzzer's main).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# Sanitizer runtimes own malloc: tests that interpose it to count allocations are left out.
if(PEMO_FUZZ OR CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(PEMO_SANITIZED ON)
else()
  set(PEMO_SANITIZED OFF)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(PemoDependencies)
include(PemoHelpers)
include(PemoCostPlugin OPTIONAL)

# Build-tree layout mirrors the install tree so the pemo binary finds plugins the same way in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(PEMO_BUILD_PLUGIN_DIR "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/pemo/plugins")
set(PEMO_INSTALL_PLUGIN_DIR "${CMAKE_INSTALL_LIBDIR}/pemo/plugins")

foreach(module core multibody spline solvers tasks plugins apps)
  if(EXISTS "${PROJECT_SOURCE_DIR}/${module}/CMakeLists.txt")
    add_subdirectory(${module})
  endif()
endforeach()

pemo_add_umbrella()
pemo_install_package()

if(PEMO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# After enable_testing(), so its pytest suite is a ctest test.
add_subdirectory(python)
