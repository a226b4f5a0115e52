# A tiny embedding project: proves that an installed cfplan is usable with
# find_package(cfplan) + target_link_libraries(... cfplan::cfplan).
cmake_minimum_required(VERSION 3.22)
project(cfplan_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(cfplan REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE cfplan::cfplan)
