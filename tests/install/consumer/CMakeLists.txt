# A tiny user project: finds an installed gur and links gur::fast alone.
cmake_minimum_required(VERSION 3.25)
project(gur_consumer LANGUAGES CXX)
find_package(gur 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE gur::fast)
