# Install this build into a scratch prefix (a fixture other tests may require as
# `pemo_installed`), then use it from outside the tree as a user would: find_package(pemo 0.2)
# with pemo's flags and with -march=native, pkg-config, and the package's version check.
set(PEMO_TEST_PREFIX "${PROJECT_BINARY_DIR}/test-install" CACHE INTERNAL "")

add_test(NAME consumer.install
         COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${PEMO_TEST_PREFIX})
set_tests_properties(consumer.install PROPERTIES FIXTURES_SETUP pemo_installed)

# A consumer gets the flags pemo was built with (an executable linking sanitized pemo libraries
# needs the sanitizer runtime: asan preset), plus the flags of its flavor:
#   default     none: must build, run and match the in-tree results
#   native      -march=native: matches, or is rejected by pemo's Eigen guard where it changes
#               Eigen's configuration (AVX CPUs), as README "Using the library" says
#   dont_align  EIGEN_DONT_ALIGN: must be rejected, on any machine
set(flavors default "" match dont_align "-DEIGEN_DONT_ALIGN" reject)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  list(APPEND flavors native "-march=native" either)
endif()
while(flavors)
  list(POP_FRONT flavors flavor extra expect)
  add_test(NAME consumer.${flavor}
           COMMAND ${CMAKE_COMMAND}
                   -DPREFIX=${PEMO_TEST_PREFIX}
                   -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/app
                   -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/app-${flavor}
                   -DGENERATOR=${CMAKE_GENERATOR}
                   -DPEMO=$<TARGET_FILE:pemo>
                   -DPEMO_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                   "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
                   "-DEXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                   "-DEXTRA_FLAGS=${extra}"
                   -DEXPECT=${expect}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/build_and_run.cmake)
  set_tests_properties(consumer.${flavor} PROPERTIES FIXTURES_REQUIRED pemo_installed)
endwhile()

add_test(NAME consumer.pkg_config
         COMMAND ${CMAKE_COMMAND}
                 -DPREFIX=${PEMO_TEST_PREFIX}
                 -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
                 -DPKG_CONFIG=${PKG_CONFIG_EXECUTABLE}
                 -DCXX=${CMAKE_CXX_COMPILER}
                 -DVERSION=${PROJECT_VERSION}
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/pkg_config/main.cpp
                 -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/pkg-config-build
                 "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
                 "-DEXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/pkg_config.cmake)
set_tests_properties(consumer.pkg_config PROPERTIES FIXTURES_REQUIRED pemo_installed)

add_test(NAME consumer.version
         COMMAND ${CMAKE_COMMAND}
                 -DPREFIX=${PEMO_TEST_PREFIX}
                 -DVERSION=${PROJECT_VERSION}
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/version
                 -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/version-build
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/version.cmake)
set_tests_properties(consumer.version PROPERTIES FIXTURES_REQUIRED pemo_installed)

add_test(NAME consumer.headers
         COMMAND ${CMAKE_COMMAND} -DPREFIX=${PEMO_TEST_PREFIX}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/headers.cmake)
set_tests_properties(consumer.headers PROPERTIES FIXTURES_REQUIRED pemo_installed)

if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_OBJDUMP AND CMAKE_NM
   AND BUILD_SHARED_LIBS)
  add_test(NAME consumer.isa
           COMMAND ${CMAKE_COMMAND}
                   -DPREFIX=${PEMO_TEST_PREFIX}
                   -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
                   -DOBJDUMP=${CMAKE_OBJDUMP}
                   -DNM=${CMAKE_NM}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/isa.cmake)
  set_tests_properties(consumer.isa PROPERTIES FIXTURES_REQUIRED pemo_installed)
endif()
