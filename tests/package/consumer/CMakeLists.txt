# A project outside the moto tree: finds the installed package and links its exported targets.
cmake_minimum_required(VERSION 3.25)
project(moto_consumer LANGUAGES CXX)
find_package(moto 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE moto::estimator moto::io)
target_compile_definitions(consumer PRIVATE MOTO_DATA_DIR="${moto_DATA_DIR}")
