# cmake -P script: in the installed libraries only pemo's AVX2 kernels, internal functions
# under pemo::multibody::detail::avx2 picked at run time by the CPU, use 256- or 512-bit
# registers. Every other function, the inline Eigen code pemo instantiates among them, is built
# for the instruction set pemo's Eigen configuration was recorded with, and no AVX function is
# exported for a consumer's (or the dynamic linker's) use.
include(${CMAKE_CURRENT_LIST_DIR}/run.cmake)
file(GLOB libraries "${PREFIX}/${LIBDIR}/libpemo_*.so")
if(NOT libraries)
  message(FATAL_ERROR "no libpemo_*.so in ${PREFIX}/${LIBDIR}")
endif()
set(avx2_functions 0)
foreach(library IN LISTS libraries)
  # The functions that use a wide register (awk keeps the output small; no ';' in its program,
  # which run() would split).
  run("objdump ${library}"
      COMMAND ${OBJDUMP} -d -C --no-show-raw-insn ${library}
      COMMAND awk "/^[0-9a-f]+ <.*>:$/ { f = $0
                                          used = 0 }
                   /%[yz]mm/ && !used { print f
                                        used = 1 }"
      OUTPUT_VARIABLE wide OUTPUT_STRIP_TRAILING_WHITESPACE)
  string(REPLACE "\n" ";" wide "${wide}")
  foreach(function IN LISTS wide)
    if(NOT function MATCHES "<(void )?pemo::multibody::detail::avx2::")
      message(FATAL_ERROR "${library}: wide registers outside pemo's AVX2 kernels: ${function}")
    endif()
    math(EXPR avx2_functions "${avx2_functions} + 1")
  endforeach()
  run("nm ${library}" COMMAND ${NM} -D -C --defined-only ${library} OUTPUT_VARIABLE exported)
  if(exported MATCHES "detail::avx2::")
    message(FATAL_ERROR "${library} exports AVX2 kernels")
  endif()
endforeach()
message(STATUS "${avx2_functions} functions use AVX registers, all of them pemo's AVX2 kernels")
