# pemo_add_cost_plugin(<name> SOURCES <files...> [LIBS <targets...>]
#                      [OUTPUT_DIRECTORY <dir>] [NO_INSTALL])
#
# Builds the cost plugin <name> as the loadable module pemo_cost_<name>.so, which pemo finds by
# the bare name <name>. Works inside pemo's own tree and, through find_package(pemo CONFIG), in
# any other project. Only the entry point is exported (hidden visibility), so two plugins never
# clash and the plugin keeps its C++ internals to itself.
#
#   OUTPUT_DIRECTORY  where the module is written; default: pemo's plugin folder of the build
#                     tree in-tree, the current binary dir otherwise
#   NO_INSTALL        do not install (test-only plugins)
# Optimized like a Release build unless the project chose a build type (CMAKE_BUILD_TYPE, or
# the configuration of a multi-config generator): a cost runs at every sample of every
# evaluation, and an unoptimized one doubles the evaluation time.
# Installed to ${PEMO_COST_PLUGIN_INSTALL_DIR} (default lib/pemo/plugins under the prefix,
# where pemo looks).

get_filename_component(_pemo_cost_plugin_src "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
if(EXISTS "${_pemo_cost_plugin_src}/tasks/include/pemo/tasks/cost_sdk.hpp")
  set(_PEMO_COST_PLUGIN_IN_TREE ON)
else()
  set(_PEMO_COST_PLUGIN_IN_TREE OFF)
endif()

# In pemo's tree the SDK target is defined here and exported with pemo's targets; an installed
# package brings it as the imported pemo::cost_sdk.
if(_PEMO_COST_PLUGIN_IN_TREE AND NOT TARGET pemo_cost_sdk)
  add_library(pemo_cost_sdk INTERFACE)
  add_library(pemo::cost_sdk ALIAS pemo_cost_sdk)
  set_target_properties(pemo_cost_sdk PROPERTIES EXPORT_NAME cost_sdk)
  target_include_directories(pemo_cost_sdk INTERFACE
    $<BUILD_INTERFACE:${_pemo_cost_plugin_src}/tasks/include>
    $<INSTALL_INTERFACE:include>)
  target_link_libraries(pemo_cost_sdk INTERFACE Eigen3::Eigen nlohmann_json::nlohmann_json)
  target_compile_features(pemo_cost_sdk INTERFACE cxx_std_17)
  install(TARGETS pemo_cost_sdk EXPORT pemoTargets)
endif()

function(pemo_add_cost_plugin name)
  cmake_parse_arguments(ARG "NO_INSTALL" "OUTPUT_DIRECTORY" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "pemo_add_cost_plugin(${name}): no SOURCES given")
  endif()
  if(NOT name MATCHES "^[A-Za-z0-9_]+$")
    message(FATAL_ERROR "pemo_add_cost_plugin(${name}): name may hold letters, digits and _ only")
  endif()
  set(target pemo_cost_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE pemo::cost_sdk ${ARG_LIBS})
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME pemo_cost_${name}
    PREFIX ""
    SUFFIX ".so"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  # A symbol the plugin forgot to define should fail the build, not the dlopen at solve time.
  if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
    target_link_options(${target} PRIVATE "LINKER:--no-undefined")
  endif()

  if(ARG_OUTPUT_DIRECTORY)
    set(out "${ARG_OUTPUT_DIRECTORY}")
  elseif(_PEMO_COST_PLUGIN_IN_TREE AND DEFINED PEMO_BUILD_PLUGIN_DIR)
    set(out "${PEMO_BUILD_PLUGIN_DIR}")
  elseif(_PEMO_COST_PLUGIN_IN_TREE)
    set(out "${CMAKE_BINARY_DIR}/lib/pemo/plugins")
  else()
    set(out "${CMAKE_CURRENT_BINARY_DIR}")
  endif()
  set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${out}")
  # An empty build type compiles without optimization: give the plugin Release's flags then.
  get_property(multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
  if(NOT multi_config AND NOT CMAKE_BUILD_TYPE)
    separate_arguments(release_flags UNIX_COMMAND "${CMAKE_CXX_FLAGS_RELEASE}")
    target_compile_options(${target} PRIVATE ${release_flags})
  endif()

  if(_PEMO_COST_PLUGIN_IN_TREE AND COMMAND pemo_set_warnings)
    pemo_set_warnings(${target})
  endif()
  if(DEFINED PEMO_COST_PLUGIN_INSTALL_DIR)
    set(destination "${PEMO_COST_PLUGIN_INSTALL_DIR}")
  elseif(DEFINED PEMO_INSTALL_PLUGIN_DIR)
    set(destination "${PEMO_INSTALL_PLUGIN_DIR}")
  else()
    set(destination "lib/pemo/plugins")
  endif()
  if(NOT ARG_NO_INSTALL)
    install(TARGETS ${target} LIBRARY DESTINATION "${destination}")
  endif()
endfunction()
