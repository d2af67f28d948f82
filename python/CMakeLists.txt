# The Python module `pemo`: a package folder (pemo/__init__.py + the extension pemo/_pemo*.so)
# in the build tree at <build>/python/pemo, installed to PEMO_PYTHON_INSTALL_DIR/pemo.

# Debian's interpreter by default, not whatever python3 comes first on PATH (pyenv): the
# extension is built for one ABI, and Debian's python3-numpy / python3-pytest belong to it.
set(PEMO_PYTHON_EXECUTABLE "/usr/bin/python3" CACHE FILEPATH
    "Python interpreter the bindings are built for and tested with")
set(Python_EXECUTABLE "${PEMO_PYTHON_EXECUTABLE}")
find_package(Python 3 QUIET COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()

# A sanitized extension cannot load into an uninstrumented interpreter: off in asan/fuzz builds.
set(pemo_python_default OFF)
if(pybind11_FOUND AND NOT PEMO_SANITIZED)
  set(pemo_python_default ON)
endif()
option(PEMO_BUILD_PYTHON "Build the Python bindings (module pemo)" ${pemo_python_default})
if(NOT PEMO_BUILD_PYTHON)
  return()
endif()
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "PEMO_BUILD_PYTHON=ON needs pybind11 (Debian pybind11-dev) and "
                      "${PEMO_PYTHON_EXECUTABLE} with its development headers")
endif()

# Debian's convention: version-independent dist-packages under the prefix.
set(PEMO_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Install folder of the pemo Python package, relative to the prefix")

set(package_dir "${PROJECT_BINARY_DIR}/python/pemo")
file(GLOB python_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
pybind11_add_module(pemo_python MODULE NO_EXTRAS ${python_sources})
target_link_libraries(pemo_python PRIVATE pemo::pemo pemo_summary_json ${CMAKE_DL_LIBS})
target_compile_definitions(pemo_python PRIVATE PEMO_VERSION_TEXT="${PROJECT_VERSION}")
pemo_set_warnings(pemo_python)
file(RELATIVE_PATH python_to_lib "/prefix/${PEMO_PYTHON_INSTALL_DIR}/pemo"
     "/prefix/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(pemo_python PROPERTIES
  OUTPUT_NAME _pemo
  LIBRARY_OUTPUT_DIRECTORY "${package_dir}"
  INSTALL_RPATH "$ORIGIN/${python_to_lib}")

# The pure-Python part sits next to the extension so the build tree imports like an install.
file(GLOB package_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/pemo/*.py")
foreach(file ${package_files})
  get_filename_component(name ${file} NAME)
  configure_file(${file} "${package_dir}/${name}" COPYONLY)
endforeach()

install(TARGETS pemo_python LIBRARY DESTINATION "${PEMO_PYTHON_INSTALL_DIR}/pemo")
install(FILES ${package_files} DESTINATION "${PEMO_PYTHON_INSTALL_DIR}/pemo")

if(PEMO_BUILD_TESTS)
  # pytest exits 5 when it collects nothing: non-zero, so ctest fails it (no SKIP_RETURN_CODE).
  add_test(NAME python.pytest
           COMMAND ${PEMO_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PEMO_BIN=$<TARGET_FILE:pemo>;PEMO_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 600
    # Its thread test measures two solves at once against one: with another test on the other
    # core it measures the machine instead. Alone, it takes about 12 s.
    RUN_SERIAL TRUE)
endif()
