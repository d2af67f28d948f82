# Functions every pemo folder uses, so each folder's CMakeLists.txt is a single call.

# Warnings for pemo's own code only; dependencies are included as SYSTEM so they stay quiet.
function(pemo_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(PEMO_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# pemo_add_module(<folder> [DEPS ...] [PRIVATE_DEPS ...] [SOURCES ...] [EXCLUDE regex])
# Builds pemo_<folder> (alias pemo::<folder>) from <folder>/src/**.cpp plus SOURCES; EXCLUDE
# leaves out the globbed files that match (those a folder compiles into an object library).
function(pemo_add_module name)
  cmake_parse_arguments(ARG "" "EXCLUDE" "DEPS;PRIVATE_DEPS;SOURCES" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
  if(ARG_EXCLUDE)
    list(FILTER sources EXCLUDE REGEX "${ARG_EXCLUDE}")
  endif()
  add_library(pemo_${name} ${sources} ${ARG_SOURCES})
  add_library(pemo::${name} ALIAS pemo_${name})
  # Before 1.0 a minor release may break the ABI, so the soname carries major.minor.
  set_target_properties(pemo_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME pemo_${name}
                                                VERSION ${PROJECT_VERSION}
                                                SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  target_include_directories(pemo_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_include_directories(pemo_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(pemo_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  target_compile_features(pemo_${name} PUBLIC cxx_std_17)
  pemo_set_warnings(pemo_${name})
  install(TARGETS pemo_${name} EXPORT pemoTargets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set_property(GLOBAL APPEND PROPERTY PEMO_MODULES pemo_${name})
endfunction()

# The umbrella pemo::pemo links every module that exists.
function(pemo_add_umbrella)
  get_property(modules GLOBAL PROPERTY PEMO_MODULES)
  add_library(pemo_pemo INTERFACE)
  add_library(pemo::pemo ALIAS pemo_pemo)
  set_target_properties(pemo_pemo PROPERTIES EXPORT_NAME pemo)
  target_link_libraries(pemo_pemo INTERFACE ${modules})
  install(TARGETS pemo_pemo EXPORT pemoTargets)
endfunction()

function(pemo_install_package)
  include(CMakePackageConfigHelpers)
  set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/pemo)
  install(EXPORT pemoTargets NAMESPACE pemo:: DESTINATION ${config_dir})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/pemoConfig.cmake.in
    ${PROJECT_BINARY_DIR}/pemoConfig.cmake INSTALL_DESTINATION ${config_dir})
  # Before 1.0 a minor release may break the API: find_package(pemo 0.2) accepts 0.2.x only.
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/pemoConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  set(files ${PROJECT_BINARY_DIR}/pemoConfig.cmake ${PROJECT_BINARY_DIR}/pemoConfigVersion.cmake)
  if(EXISTS ${PROJECT_SOURCE_DIR}/cmake/PemoCostPlugin.cmake)
    list(APPEND files ${PROJECT_SOURCE_DIR}/cmake/PemoCostPlugin.cmake)
  endif()
  install(FILES ${files} DESTINATION ${config_dir})
  pemo_install_pkg_config()
endfunction()

# pemo.pc for `pkg-config --cflags --libs pemo`: every module's library, dependents first.
function(pemo_install_pkg_config)
  get_property(modules GLOBAL PROPERTY PEMO_MODULES)
  list(REVERSE modules)
  set(PEMO_PC_LIBS "")
  foreach(module IN LISTS modules)
    get_target_property(name ${module} OUTPUT_NAME)
    string(APPEND PEMO_PC_LIBS "-l${name} ")
  endforeach()
  string(APPEND PEMO_PC_LIBS "-pthread")
  # Shared libraries bring their own dependencies; a static pemo needs them named.
  set(PEMO_PC_REQUIRES_PRIVATE "")
  set(PEMO_PC_LIBS_PRIVATE "")
  if(NOT BUILD_SHARED_LIBS)
    set(PEMO_PC_REQUIRES_PRIVATE "yaml-cpp urdfdom ipopt nlopt_cxx")
    list(TRANSFORM CMAKE_DL_LIBS PREPEND "-l" OUTPUT_VARIABLE dl)
    string(JOIN " " PEMO_PC_LIBS_PRIVATE -lboost_filesystem ${dl})
  endif()
  set(pc_dir ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  # ${pcfiledir} keeps the file valid wherever the tree is installed (cmake --install --prefix).
  file(RELATIVE_PATH PEMO_PC_PREFIX_FROM_PCDIR /${pc_dir} /)
  string(REGEX REPLACE "/$" "" PEMO_PC_PREFIX_FROM_PCDIR "${PEMO_PC_PREFIX_FROM_PCDIR}")
  configure_file(${PROJECT_SOURCE_DIR}/cmake/pemo.pc.in ${PROJECT_BINARY_DIR}/pemo.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/pemo.pc DESTINATION ${pc_dir})
endfunction()

# pemo_add_gtest(<name> SOURCES ... [LIBS ...] [ENVIRONMENT VAR=value...] [SERIAL])
# SERIAL: its tests run alone (RUN_SERIAL), for tests that bound wall time.
function(pemo_add_gtest name)
  cmake_parse_arguments(ARG "SERIAL" "" "SOURCES;LIBS;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    PEMO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PEMO_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/tests/data/robots")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  pemo_set_warnings(${name})
  include(GoogleTest)
  set(properties "")
  if(ARG_ENVIRONMENT)
    list(APPEND properties ENVIRONMENT "${ARG_ENVIRONMENT}")
  endif()
  if(ARG_SERIAL)
    list(APPEND properties RUN_SERIAL TRUE)
  endif()
  if(properties)
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
                         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                         PROPERTIES ${properties})
  else()
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
                         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  endif()
endfunction()

# pemo_add_benchmark(<name> SOURCES ... [LIBS ...]) — built by the `benchmarks` target only.
function(pemo_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} EXCLUDE_FROM_ALL ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE
    PEMO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PEMO_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/tests/data/robots")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
  pemo_set_warnings(${name})
  add_dependencies(benchmarks ${name})
endfunction()
