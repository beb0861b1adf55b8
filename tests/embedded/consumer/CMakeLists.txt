# consumer: out-of-tree CMake project that uses the installed ssi package
# through find_package(ssi CONFIG) and its exported target ssi::ssi_core.
cmake_minimum_required(VERSION 3.25)
project(ssi_consumer LANGUAGES C)
find_package(ssi 0.1 REQUIRED CONFIG)
add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE ssi::ssi_core)
