# A project outside the MCL tree that uses an installed MCL: the C++ libraries and the C API.
cmake_minimum_required(VERSION 3.20)
project(mcl_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(MCL 1 CONFIG REQUIRED)

add_executable(consumer_cpp consumer.cpp)
target_link_libraries(consumer_cpp PRIVATE MCL::engine)

add_executable(consumer_c consumer.c)
set_target_properties(consumer_c PROPERTIES C_STANDARD 11)
target_link_libraries(consumer_c PRIVATE MCL::c)

# Both in one program: one ANTLR runtime for the process (docs/embedding.md).
add_executable(consumer_mixed consumer_mixed.cpp)
target_link_libraries(consumer_mixed PRIVATE MCL::engine MCL::c)
set_target_properties(consumer_mixed PROPERTIES MCL_SHARED_ANTLR4 ON)

# The levels of detail and the compression: MCL::engine_meshopt, which brings meshoptimizer.
add_executable(consumer_lod consumer_lod.cpp)
target_link_libraries(consumer_lod PRIVATE MCL::engine_meshopt)
