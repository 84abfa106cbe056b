# cmake --install: the libraries, their public headers, the command-line tools and the CMake
# package MCL, so that another project builds against an installed tree with
#   find_package(MCL CONFIG REQUIRED)
#   target_link_libraries(app PRIVATE MCL::engine)   # C++: MCL::lang, MCL::project, MCL::engine
#   target_link_libraries(app PRIVATE MCL::engine_meshopt)  # levels of detail, meshopt compression
#   target_link_libraries(app PRIVATE MCL::c)        # C: libmcl.so and mcl.h
# (docs/embedding.md). The C++ libraries are static; MCLConfig.cmake finds what they link.
include(CMakePackageConfigHelpers)

set(MCL_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/MCL CACHE STRING "Where MCLConfig.cmake is installed")

set_target_properties(mcl_lang PROPERTIES EXPORT_NAME lang)
set_target_properties(mcl_project PROPERTIES EXPORT_NAME project)
set_target_properties(mcl_engine PROPERTIES EXPORT_NAME engine)
set_target_properties(mcl_engine_meshopt PROPERTIES EXPORT_NAME engine_meshopt)

set(MCL_INSTALLED_LIBRARIES mcl_lang mcl_project mcl_engine mcl_engine_meshopt)
if(TARGET mcl_c)
  list(APPEND MCL_INSTALLED_LIBRARIES mcl_c)
endif()
install(TARGETS ${MCL_INSTALLED_LIBRARIES}
  EXPORT MCLTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

set(MCL_INSTALLED_HEADERS ${PROJECT_SOURCE_DIR}/lang/include/mcl ${PROJECT_SOURCE_DIR}/project/include/mcl
    ${PROJECT_BINARY_DIR}/project/include/mcl ${PROJECT_SOURCE_DIR}/engine/include/mcl)
if(TARGET mcl_c)
  list(APPEND MCL_INSTALLED_HEADERS ${PROJECT_SOURCE_DIR}/capi/include/mcl ${PROJECT_BINARY_DIR}/capi/include/mcl)
endif()
install(DIRECTORY ${MCL_INSTALLED_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

set(MCL_INSTALLED_TOOLS)
foreach(tool mcl-check mcl-fmt mcl-gen mcl-part mcl-lsp)
  if(TARGET ${tool})
    list(APPEND MCL_INSTALLED_TOOLS ${tool})
  endif()
endforeach()
install(TARGETS ${MCL_INSTALLED_TOOLS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

install(EXPORT MCLTargets NAMESPACE MCL:: DESTINATION ${MCL_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/MCLConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/MCLConfig.cmake INSTALL_DESTINATION ${MCL_INSTALL_CMAKEDIR})
# Within a major version the C API and the package's targets stay compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/MCLConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/MCLConfig.cmake ${PROJECT_BINARY_DIR}/cmake/MCLConfigVersion.cmake
  DESTINATION ${MCL_INSTALL_CMAKEDIR})
