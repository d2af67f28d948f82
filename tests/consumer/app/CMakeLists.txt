# A project outside pemo's tree, using it the way a user would.
cmake_minimum_required(VERSION 3.22)
project(pemo_consumer LANGUAGES CXX)
find_package(pemo CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE pemo::pemo)
