# A cost plugin built outside pemo's source tree, against an installed pemo:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<pemo prefix> && cmake --build build
#   cmake --install build --prefix <prefix>   # -> <prefix>/lib/pemo/plugins/
# pemo_add_cost_plugin() compiles it optimized (Release) unless CMAKE_BUILD_TYPE says otherwise.
cmake_minimum_required(VERSION 3.22)
project(pemo_tool_acceleration LANGUAGES CXX)

find_package(pemo CONFIG REQUIRED)  # brings pemo::cost_sdk and pemo_add_cost_plugin()

pemo_add_cost_plugin(tool_acceleration SOURCES tool_acceleration.cpp)
