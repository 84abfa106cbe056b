# mcl_project: what every tool shares about a project — the configuration file, the source
# loader with editor overlays, the one finalize step over an analysis's findings, the rule that
# decides whether a program may be generated, the text/gcc renderer of findings and the version.
# It depends on lang only; no tool's library may be used here.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/mcl/project/version.h @ONLY)

file(GLOB MCL_PROJECT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mcl_project STATIC ${MCL_PROJECT_SOURCES})
target_include_directories(mcl_project PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mcl_project PUBLIC mcl_lang PRIVATE nlohmann_json::nlohmann_json $<BUILD_INTERFACE:mcl_warnings>)
