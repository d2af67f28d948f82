# Everything of the tool but main() is an internal static library, so that the tests of its
# output writers (tests/apps) link the same objects instead of compiling them again.
file(GLOB app_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
list(REMOVE_ITEM app_sources "${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp")
add_library(pemo_app STATIC ${app_sources})
target_include_directories(pemo_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pemo_app PUBLIC pemo::pemo CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(pemo_app PRIVATE
  PEMO_SOURCE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
pemo_set_warnings(pemo_app)

add_executable(pemo src/main.cpp)
target_link_libraries(pemo PRIVATE pemo_app pemo_ipopt_clock)
pemo_set_warnings(pemo)
install(TARGETS pemo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# `pemo paper` finds the problems at <prefix>/share/pemo/examples when installed.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pemo/examples)
# examples/robots/*.yaml name their URDFs as ../../tests/data/robots/..., so the robots (with
# their licence) sit at the same place relative to the installed examples.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tests/data/robots/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/pemo/tests/data/robots)
