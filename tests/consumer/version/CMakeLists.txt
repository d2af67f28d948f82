# Which versions find_package(pemo <version> CONFIG) accepts from the installed package; the
# consumer test (version.cmake) reads the lines this prints.
cmake_minimum_required(VERSION 3.22)
project(pemo_version_check LANGUAGES CXX)
foreach(request IN LISTS REQUESTS)
  find_package(pemo ${request} CONFIG QUIET)
  message(STATUS "request ${request}: found=${pemo_FOUND} version=${pemo_VERSION}")
  unset(pemo_FOUND)
  unset(pemo_VERSION)
endforeach()
