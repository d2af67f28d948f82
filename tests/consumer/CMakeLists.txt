# Install this build into a scratch prefix (a fixture other tests may require as
# `pemo_installed`), then build and run an outside project against it with find_package(pemo).
set(PEMO_TEST_PREFIX "${PROJECT_BINARY_DIR}/test-install" CACHE INTERNAL "")

add_test(NAME consumer.install
         COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${PEMO_TEST_PREFIX})
set_tests_properties(consumer.install PROPERTIES FIXTURES_SETUP pemo_installed)

add_test(NAME consumer.build_and_run
         COMMAND ${CMAKE_COMMAND}
                 -DPREFIX=${PEMO_TEST_PREFIX}
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/app
                 -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/app-build
                 -DGENERATOR=${CMAKE_GENERATOR}
                 # An executable linking sanitized pemo libraries needs the sanitizer runtime
                 # first (asan preset): it is built with the flags pemo was built with.
                 "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
                 "-DEXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/build_and_run.cmake)
set_tests_properties(consumer.build_and_run PROPERTIES FIXTURES_REQUIRED pemo_installed
                     PASS_REGULAR_EXPRESSION "consumer ok")
