# cmake -P script: compiles, links and runs a program against the installed pemo with nothing
# but `pkg-config --cflags --libs pemo` (and the flags pemo was built with, which the
# sanitizer builds need), the way a Makefile user would.
include(${CMAKE_CURRENT_LIST_DIR}/run.cmake)
set(ENV{PKG_CONFIG_PATH} "${PREFIX}/${LIBDIR}/pkgconfig")
run("pkg-config --modversion pemo" COMMAND ${PKG_CONFIG} --modversion pemo
    OUTPUT_VARIABLE version OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT version STREQUAL VERSION)
  message(FATAL_ERROR "pkg-config --modversion pemo: '${version}', expected ${VERSION}")
endif()
run("pkg-config --cflags --libs pemo" COMMAND ${PKG_CONFIG} --cflags --libs pemo
    OUTPUT_VARIABLE pc OUTPUT_STRIP_TRAILING_WHITESPACE)
message(STATUS "pkg-config --cflags --libs pemo: ${pc}")
separate_arguments(pc UNIX_COMMAND "${pc}")
separate_arguments(cxx_flags UNIX_COMMAND "${CXX_FLAGS}")
separate_arguments(link_flags UNIX_COMMAND "${EXE_LINKER_FLAGS}")
file(MAKE_DIRECTORY "${BINARY}")
# The prefix is not on the loader's path: the program records it (what LD_LIBRARY_PATH does).
run("compiling with pkg-config's flags"
    COMMAND ${CXX} -std=c++17 ${cxx_flags} ${SOURCE} -o ${BINARY}/pkg_config_consumer ${pc}
            ${link_flags} -Wl,-rpath,${PREFIX}/${LIBDIR})
execute_process(COMMAND ${BINARY}/pkg_config_consumer
                        ${PREFIX}/share/pemo/examples/humanoid_arm/humanoid_arm.urdf
                OUTPUT_VARIABLE out RESULT_VARIABLE rc)
message(STATUS "${out}")
if(NOT rc EQUAL 0 OR NOT out MATCHES "pkg-config consumer ok")
  message(FATAL_ERROR "the pkg-config consumer failed (${rc})")
endif()
