# Everything of the tool but main() is an internal static library, so that the tests of its
# output writers (tests/apps) link the same objects instead of compiling them again.
# summary.json's builder is also the Python bindings' result summary: one piece of code for both.
add_library(pemo_summary_json STATIC src/summary_json.cpp)
target_include_directories(pemo_summary_json PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pemo_summary_json PUBLIC pemo::pemo nlohmann_json::nlohmann_json)
pemo_set_warnings(pemo_summary_json)

file(GLOB app_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
list(REMOVE_ITEM app_sources "${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/src/summary_json.cpp")
# animation.html inlines three.js r111 and its OrbitControls from Debian's libjs-three, compiled
# into the binary so that a page opens with no network and pemo needs no data files at run time.
find_file(PEMO_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH)
find_file(PEMO_ORBIT_CONTROLS_JS OrbitControls.js
          PATHS /usr/share/javascript/three/examples/js/controls NO_DEFAULT_PATH)
if(NOT PEMO_THREE_JS OR NOT PEMO_ORBIT_CONTROLS_JS)
  message(FATAL_ERROR "three.js not found: install libjs-three (scripts/debian-packages.txt)")
endif()
set(pemo_assets_cpp "${CMAKE_CURRENT_BINARY_DIR}/animation_assets.cpp")
set(pemo_asset_list
    "kThreeJs=${PEMO_THREE_JS}" "kOrbitControlsJs=${PEMO_ORBIT_CONTROLS_JS}"
    "kAnimationHtml=${CMAKE_CURRENT_SOURCE_DIR}/assets/animation.html"
    "kAnimationViewerJs=${CMAKE_CURRENT_SOURCE_DIR}/assets/animation_viewer.js")
string(REPLACE ";" "|" pemo_asset_arg "${pemo_asset_list}")
add_custom_command(
  OUTPUT ${pemo_assets_cpp}
  COMMAND ${CMAKE_COMMAND} "-DASSETS=${pemo_asset_arg}" -DOUTPUT=${pemo_assets_cpp}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake ${PEMO_THREE_JS} ${PEMO_ORBIT_CONTROLS_JS}
          ${CMAKE_CURRENT_SOURCE_DIR}/assets/animation.html
          ${CMAKE_CURRENT_SOURCE_DIR}/assets/animation_viewer.js
  COMMENT "Embedding the animation page's scripts"
  VERBATIM)

# Each script is one string literal, far longer than the 4095 characters ISO C++ promises.
set_source_files_properties(${pemo_assets_cpp} PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)
add_library(pemo_app STATIC ${app_sources} ${pemo_assets_cpp})
target_include_directories(pemo_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pemo_app PUBLIC pemo::pemo pemo_summary_json CLI11::CLI11
                                       nlohmann_json::nlohmann_json yaml-cpp)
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
