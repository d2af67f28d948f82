# cmake -P script: in the installed libraries only pemo's AVX2 kernels, internal functions
# under pemo::multibody::detail::avx2 picked at run time by the CPU, use 256- or 512-bit
# registers. Every other function, the inline Eigen code pemo instantiates among them, is built
# for the instruction set pemo's Eigen configuration was recorded with, and no AVX function is
# exported for a consumer's (or the dynamic linker's) use.
file(GLOB libraries "${PREFIX}/${LIBDIR}/libpemo_*.so")
if(NOT libraries)
  message(FATAL_ERROR "no libpemo_*.so in ${PREFIX}/${LIBDIR}")
endif()
set(avx2_functions 0)
foreach(library IN LISTS libraries)
  # Function headers and the first use of a wide register in each: awk keeps the output small.
  execute_process(COMMAND ${OBJDUMP} -d -C --no-show-raw-insn ${library}
                  COMMAND awk "/^[0-9a-f]+ <.*>:$/ { f = $0; used = 0 }
                               /%[yz]mm/ && !used { print f; used = 1 }"
                  OUTPUT_VARIABLE wide RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "objdump ${library} failed (${rc})")
  endif()
  string(REPLACE "\n" ";" wide "${wide}")
  foreach(function IN LISTS wide)
    if(NOT function MATCHES "<(void )?pemo::multibody::detail::avx2::")
      message(FATAL_ERROR "${library}: wide registers outside pemo's AVX2 kernels: ${function}")
    endif()
    math(EXPR avx2_functions "${avx2_functions} + 1")
  endforeach()
  execute_process(COMMAND ${NM} -D -C --defined-only ${library}
                  OUTPUT_VARIABLE exported RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "nm ${library} failed (${rc})")
  endif()
  if(exported MATCHES "detail::avx2::")
    message(FATAL_ERROR "${library} exports AVX2 kernels")
  endif()
endforeach()
message(STATUS "${avx2_functions} functions use AVX registers, all of them pemo's AVX2 kernels")
