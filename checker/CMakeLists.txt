# mcl_checker: file discovery, checking in parallel, fixes and the output formats
# of mcl-check. The executable is only argument parsing on top of it.
find_package(CLI11 REQUIRED)

# Base of the documentation the SARIF help links point to (…/diagnostics.md#mcl002).
set(MCL_DOCS_URL "https://github.com/mcl-lang/mcl/blob/main/docs/" CACHE STRING
    "Base URL of the docs/ folder, used for the help links in mcl-check's SARIF output")

file(GLOB MCL_CHECKER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mcl_checker STATIC ${MCL_CHECKER_SOURCES})
target_include_directories(mcl_checker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mcl_checker PUBLIC mcl_project mcl_lang Threads::Threads PRIVATE nlohmann_json::nlohmann_json mcl_warnings)

# The executable supplies the engine's part loader (PartCache) for the model-aware checks
# (MCL010-012, 105, 106, 108); the library only sees lang's ModelProvider interface.
add_executable(mcl-check mcl-check.cpp)
target_link_libraries(mcl-check PRIVATE mcl_checker mcl_engine CLI11::CLI11 mcl_warnings mcl_tool_linking)
target_compile_definitions(mcl-check PRIVATE MCL_DOCS_URL="${MCL_DOCS_URL}")

# mcl-fmt: the formatter of lang on the checker's file discovery and atomic writes.
add_executable(mcl-fmt mcl-fmt.cpp)
target_link_libraries(mcl-fmt PRIVATE mcl_checker CLI11::CLI11 mcl_warnings mcl_tool_linking)
