cmake_minimum_required(VERSION 3.20)
project(mcl LANGUAGES C CXX VERSION 1.1.0)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The static libraries are linked into shared ones: the C API's libmcl.so (capi/) and the
# Python module.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(MCL_BUILD_TESTS "Build the Catch2 test suite" ON)
option(MCL_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(MCL_FUZZ "Build libFuzzer targets (needs clang)" OFF)

# The libraries are linked into shared objects too (the Python module), so all code is
# position independent; on x86-64 this costs nothing measurable (bench/bench_generate).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# The Python module (python/, docs/python.md). AUTO (the default) builds it whenever Python's
# headers and Debian's pybind11-dev are found, decided again at every configure, so a build
# folder first configured without them (scripts/quickstart.sh) gains the module once
# scripts/setup.sh has installed them. Debian's interpreter comes first (python3-numpy and
# python3-pytest install for it), not whichever python3 is earlier in PATH.
set(MCL_BUILD_PYTHON AUTO CACHE STRING "Build the Python module mcl: AUTO (when found), ON or OFF")
set_property(CACHE MCL_BUILD_PYTHON PROPERTY STRINGS AUTO ON OFF)
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
set(MCL_PYTHON_MODULE OFF)
if(MCL_BUILD_PYTHON STREQUAL "OFF")
  find_package(Python3 COMPONENTS Interpreter)  # the batch tests run under pytest
else()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(MCL_PYTHON_MODULE ON)
  elseif(MCL_BUILD_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "MCL_BUILD_PYTHON is ON but Python's headers or pybind11 were not found "
                        "(Debian: apt-get install python3-dev pybind11-dev)")
  endif()
endif()
message(STATUS "Python module mcl: ${MCL_PYTHON_MODULE} (MCL_BUILD_PYTHON=${MCL_BUILD_PYTHON})")

# Warnings apply to our own targets only, never to generated ANTLR code.
add_library(mcl_warnings INTERFACE)
target_compile_options(mcl_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)

include(GNUInstallDirs)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The command-line tools are linked statically where the toolchain can: a short-lived process
# (`mcl-check` in a pre-commit hook, `mcl-part --json` in a script) otherwise spends more time
# loading and relocating the C++ runtime than checking (docs/architecture.md, "Static tools").
# Sanitizer builds cannot link statically and keep the shared runtime.
include(CheckCXXSourceCompiles)
set(MCL_STATIC_TOOLS_DEFAULT OFF)
if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize" AND NOT MCL_FUZZ)
  set(CMAKE_REQUIRED_LINK_OPTIONS -static)
  check_cxx_source_compiles("#include <thread>\nint main() { std::thread t([] {}); t.join(); }" MCL_CAN_LINK_STATIC)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  set(MCL_STATIC_TOOLS_DEFAULT ${MCL_CAN_LINK_STATIC})
endif()
option(MCL_STATIC_TOOLS "Link the command-line tools statically" ${MCL_STATIC_TOOLS_DEFAULT})
add_library(mcl_tool_linking INTERFACE)
if(MCL_STATIC_TOOLS)
  target_link_options(mcl_tool_linking INTERFACE -static)
endif()

# One library target per top-level folder: mcl_lang, mcl_project (what every tool shares), mcl_engine,
# mcl_checker, mcl_lsp, and mcl_c (the C API, libmcl.so).
add_subdirectory(lang)
add_subdirectory(project)
# The fuzz build (clang, sanitizer runtimes for executables only) has no use for libmcl.so.
set(MCL_LAYERS engine checker lsp)
if(NOT MCL_FUZZ)
  list(APPEND MCL_LAYERS capi)
endif()
if(MCL_PYTHON_MODULE)
  list(APPEND MCL_LAYERS python)
endif()
foreach(dir ${MCL_LAYERS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# What the README's first command builds (scripts/quickstart.sh): the command-line tools alone.
add_custom_target(mcl_tools)
foreach(tool mcl-check mcl-fmt mcl-gen mcl-part mcl-lsp)
  if(TARGET ${tool})
    add_dependencies(mcl_tools ${tool})
  endif()
endforeach()

# cmake --install: libraries, headers, tools and the CMake package MCL (docs/embedding.md).
include(cmake/MCLInstall.cmake)

if(MCL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MCL_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(MCL_FUZZ)
  add_subdirectory(fuzz)
endif()
