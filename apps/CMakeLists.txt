# summary.json's builder is also the Python bindings' result summary: one piece of code for both.
add_library(pemo_summary_json STATIC src/summary_json.cpp)
target_include_directories(pemo_summary_json PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pemo_summary_json PUBLIC pemo::pemo nlohmann_json::nlohmann_json)
pemo_set_warnings(pemo_summary_json)

file(GLOB app_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
list(REMOVE_ITEM app_sources "${CMAKE_CURRENT_SOURCE_DIR}/src/summary_json.cpp")
add_executable(pemo ${app_sources})
target_link_libraries(pemo PRIVATE pemo::pemo pemo_summary_json CLI11::CLI11
                                   nlohmann_json::nlohmann_json)
target_compile_definitions(pemo PRIVATE PEMO_BUILD_PLUGIN_DIR="${PEMO_BUILD_PLUGIN_DIR}"
                                        PEMO_INSTALL_PLUGIN_SUBDIR="${PEMO_INSTALL_PLUGIN_DIR}"
                                        PEMO_SOURCE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
pemo_set_warnings(pemo)
install(TARGETS pemo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# `pemo paper` finds the problems at <prefix>/share/pemo/examples when installed.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pemo/examples)
