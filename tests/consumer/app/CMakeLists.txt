# A project outside pemo's tree, using it the way a user would.
cmake_minimum_required(VERSION 3.22)
project(pemo_consumer LANGUAGES CXX)
find_package(pemo 0.2 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE pemo::pemo)
# Eigen alone, with the same flags: what the guard in pemo's headers will compare.
add_executable(eigen_config eigen_config.cpp)
target_link_libraries(eigen_config PRIVATE Eigen3::Eigen)
