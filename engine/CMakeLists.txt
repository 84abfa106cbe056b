# mcl_engine: part loaders (COLLADA, glTF), model metadata for lang, generator, glTF/OBJ export.
find_package(glm REQUIRED)
find_package(CLI11 REQUIRED)
find_package(meshoptimizer CONFIG REQUIRED)

file(GLOB MCL_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(mcl_engine STATIC ${MCL_ENGINE_SOURCES})
target_include_directories(mcl_engine PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mcl_engine PUBLIC mcl_lang glm::glm nlohmann_json::nlohmann_json Threads::Threads
                                 PRIVATE $<BUILD_INTERFACE:mcl_warnings>)

# mcl_engine_meshopt: what needs meshoptimizer — levels of detail (lod_builder.h) and
# EXT_meshopt_compression (meshopt_compression.h). A library of its own because Debian ships
# meshoptimizer only as a shared library: a program that links it cannot be static, and only
# mcl-gen needs it (docs/architecture.md, "Static tools").
file(GLOB MCL_ENGINE_MESHOPT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/meshopt/*.cpp)
add_library(mcl_engine_meshopt STATIC ${MCL_ENGINE_MESHOPT_SOURCES})
target_link_libraries(mcl_engine_meshopt PUBLIC mcl_engine meshoptimizer::meshoptimizer
                                         PRIVATE $<BUILD_INTERFACE:mcl_warnings>)
get_target_property(MCL_MESHOPT_TYPE meshoptimizer::meshoptimizer TYPE)

# Command-line tools: engine/tools/<name>.cpp → executable <name> (mcl-gen, mcl-part).
file(GLOB MCL_ENGINE_TOOLS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cpp)
foreach(tool ${MCL_ENGINE_TOOLS})
  get_filename_component(name ${tool} NAME_WE)
  add_executable(${name} ${tool})
  # The project layer: configuration, finalize and the generation rule, the renderer, the version.
  target_link_libraries(${name} PRIVATE mcl_engine mcl_project CLI11::CLI11 mcl_warnings)
  if(name STREQUAL "mcl-gen")
    target_link_libraries(${name} PRIVATE mcl_engine_meshopt)
    # A static program cannot link the shared libmeshoptimizer.so: mcl-gen links dynamically
    # unless meshoptimizer is a static library.
    if(MCL_MESHOPT_TYPE STREQUAL "STATIC_LIBRARY")
      target_link_libraries(${name} PRIVATE mcl_tool_linking)
    endif()
  else()
    target_link_libraries(${name} PRIVATE mcl_tool_linking)
  endif()
endforeach()
