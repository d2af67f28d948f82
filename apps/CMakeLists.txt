file(GLOB app_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_executable(pemo ${app_sources})
target_link_libraries(pemo PRIVATE pemo::pemo CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(pemo PRIVATE PEMO_BUILD_PLUGIN_DIR="${PEMO_BUILD_PLUGIN_DIR}"
                                        PEMO_INSTALL_PLUGIN_SUBDIR="${PEMO_INSTALL_PLUGIN_DIR}"
                                        PEMO_SOURCE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
pemo_set_warnings(pemo)
install(TARGETS pemo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# `pemo paper` finds the problems at <prefix>/share/pemo/examples when installed.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pemo/examples)
# examples/robots/*.yaml name their URDFs as ../../tests/data/robots/..., so the robots (with
# their licence) sit at the same place relative to the installed examples.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tests/data/robots/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/pemo/tests/data/robots)
