# A project outside strata that uses the installed libraries the way a user's would: if the
# export or the package configuration breaks, this stops configuring or linking.
cmake_minimum_required(VERSION 3.22)
project(strata_consumer C CXX)
find_package(strata 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE strata::mapping strata::planning)
target_compile_features(consumer PRIVATE cxx_std_17)
