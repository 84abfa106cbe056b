# The Python module `mcl` (docs/python.md): python/mcl/*.py plus the native part _mcl, which binds
# the C++ libraries directly. The package is assembled in <build>/python/mcl/, so
# PYTHONPATH=<build>/python imports it straight from the build tree.
pybind11_add_module(mcl_python MODULE src/module.cpp src/session.cpp src/diagnostics.cpp src/vehicle.cpp)
set_target_properties(mcl_python PROPERTIES OUTPUT_NAME _mcl
                                            LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/mcl)
target_link_libraries(mcl_python PRIVATE mcl_engine mcl_project mcl_warnings)

file(GLOB MCL_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mcl/*.py)
set(MCL_PYTHON_COPIES)
foreach(source ${MCL_PYTHON_SOURCES})
  get_filename_component(name ${source} NAME)
  set(copy ${PROJECT_BINARY_DIR}/python/mcl/${name})
  add_custom_command(OUTPUT ${copy} COMMAND ${CMAKE_COMMAND} -E copy ${source} ${copy} DEPENDS ${source}
                     COMMENT "Copying python/mcl/${name}")
  list(APPEND MCL_PYTHON_COPIES ${copy})
endforeach()
add_custom_target(mcl_python_sources DEPENDS ${MCL_PYTHON_COPIES})
add_dependencies(mcl_python mcl_python_sources)
