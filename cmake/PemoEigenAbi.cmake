# pemo_record_eigen_abi(<header>)
#
# Eigen types are part of pemo's public API, and their layout and Eigen's heap allocator follow
# the compile flags (-mavx, -march=native, EIGEN_* macros). This compiles
# cmake/eigen_abi_probe.cpp with the flags pemo's libraries get, reads back what Eigen made of
# them and writes <header> from core/eigen_abi.hpp.in: the recorded values plus a compile-time
# check of the including code against them. pemo's own sources include it too, so a record
# that did not match pemo's build would stop pemo's build, not a consumer's run.
function(pemo_record_eigen_abi header)
  set(probe_dir "${CMAKE_CURRENT_BINARY_DIR}/eigen_abi_probe")
  # Flags that reach pemo's targets besides CMAKE_CXX_FLAGS[_<config>] (which try_compile
  # applies itself for CMAKE_TRY_COMPILE_CONFIGURATION): the directory's options and macros.
  get_directory_property(options COMPILE_OPTIONS)
  get_directory_property(definitions COMPILE_DEFINITIONS)
  list(TRANSFORM definitions PREPEND "-D")
  set(probe "${PROJECT_SOURCE_DIR}/cmake/eigen_abi_probe.cpp")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${probe}")
  set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
  if(CMAKE_BUILD_TYPE)
    set(CMAKE_TRY_COMPILE_CONFIGURATION ${CMAKE_BUILD_TYPE})
  endif()
  try_compile(compiled "${probe_dir}" SOURCES "${probe}"
    COMPILE_DEFINITIONS ${options} ${definitions}
    LINK_LIBRARIES Eigen3::Eigen
    CXX_STANDARD ${CMAKE_CXX_STANDARD} CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF
    OUTPUT_VARIABLE log
    COPY_FILE "${probe_dir}/probe.a")
  if(NOT compiled)
    message(FATAL_ERROR "pemo: cannot compile the Eigen configuration probe:\n${log}")
  endif()
  # A string may start with bytes of the symbol before it; the tag finds it.
  file(STRINGS "${probe_dir}/probe.a" strings REGEX "PEMO_EIGEN_(ABI|SIMD):")
  if(NOT strings MATCHES "PEMO_EIGEN_ABI:([0-9:]+)")
    message(FATAL_ERROR "pemo: the Eigen configuration probe holds no readable record "
                        "(${probe_dir}/probe.a; link-time optimization flags hide it)")
  endif()
  string(REPLACE ":" ";" record "${CMAKE_MATCH_1}")
  string(REGEX MATCH "PEMO_EIGEN_SIMD:[^;]+" simd "${strings}")
  set(names WORLD_VERSION MAJOR_VERSION MINOR_VERSION MAX_ALIGN_BYTES MAX_STATIC_ALIGN_BYTES
            MALLOC_ALREADY_ALIGNED INDEX_BYTES ROW_MAJOR)
  list(LENGTH names expected)
  list(LENGTH record found)
  if(NOT found EQUAL expected)
    message(FATAL_ERROR "pemo: the Eigen configuration probe's record is malformed: ${record}")
  endif()
  foreach(name value IN ZIP_LISTS names record)
    math(EXPR PEMO_EIGEN_${name} "${value} + 0")  # drops the leading zeros
  endforeach()
  string(REPLACE "PEMO_EIGEN_SIMD:" "" PEMO_EIGEN_SIMD "${simd}")

  # What the guard's messages say pemo was built with; quotes would end the message early.
  string(JOIN " " flags ${CMAKE_CXX_FLAGS} ${options})
  string(REPLACE "\"" "'" flags "${flags}")
  string(REPLACE "\\" "/" flags "${flags}")
  if(PEMO_EIGEN_ROW_MAJOR)
    set(order "row-major")
  else()
    set(order "column-major")
  endif()
  set(PEMO_EIGEN_ABI_SUMMARY
      "pemo ${PROJECT_VERSION} was built with the flags '${flags}' (CMAKE_CXX_FLAGS and compile options), Eigen ${PEMO_EIGEN_WORLD_VERSION}.${PEMO_EIGEN_MAJOR_VERSION}.${PEMO_EIGEN_MINOR_VERSION} vectorizing with ${PEMO_EIGEN_SIMD}: EIGEN_MAX_ALIGN_BYTES=${PEMO_EIGEN_MAX_ALIGN_BYTES}, EIGEN_MAX_STATIC_ALIGN_BYTES=${PEMO_EIGEN_MAX_STATIC_ALIGN_BYTES}, EIGEN_MALLOC_ALREADY_ALIGNED=${PEMO_EIGEN_MALLOC_ALREADY_ALIGNED}, ${PEMO_EIGEN_INDEX_BYTES}-byte Eigen::Index, ${order} by default")
  message(STATUS "pemo: ${PEMO_EIGEN_ABI_SUMMARY}")
  configure_file("${PROJECT_SOURCE_DIR}/core/eigen_abi.hpp.in" "${header}" @ONLY)
endfunction()
