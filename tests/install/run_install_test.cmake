# Driven by the install_consumer test (tests/install/CMakeLists.txt).
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "install test: ${what} failed (${status}):\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK_DIR}/prefix)
set(consumer ${WORK_DIR}/consumer)
file(REMOVE_RECURSE ${WORK_DIR})

run("cmake --install" ${CMAKE_COMMAND} --install ${MCL_BUILD_DIR} --prefix ${prefix})

foreach(file include/mcl/mcl.h include/mcl/mcl_version.h include/mcl/engine/generator.h
             include/mcl/project/version.h lib/cmake/MCL/MCLConfig.cmake lib/cmake/MCL/MCLConfigVersion.cmake
             bin/mcl-gen bin/mcl-check bin/mcl-fmt bin/mcl-part bin/mcl-lsp)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "install test: ${file} was not installed")
  endif()
endforeach()

# libmcl.so exports the functions of mcl.h and nothing else.
file(GLOB libmcl ${prefix}/lib/libmcl.so.*.*.*)
if(NOT libmcl)
  message(FATAL_ERROR "install test: lib/libmcl.so.<version> was not installed")
endif()
run("nm -D" ${NM} -D --defined-only ${libmcl})
string(REPLACE "\n" ";" symbols "${last_output}")
set(exported 0)
foreach(line ${symbols})
  if(line MATCHES "^[0-9a-f]+ ([A-Za-z]) (.+)$")
    set(name ${CMAKE_MATCH_2})
    if(name MATCHES "^mcl_")
      math(EXPR exported "${exported} + 1")
    elseif(NOT name MATCHES "^MCL_1$")
      message(FATAL_ERROR "install test: libmcl.so exports '${name}', which is not a function of mcl.h")
    endif()
  endif()
endforeach()
if(exported LESS 20)
  message(FATAL_ERROR "install test: libmcl.so exports only ${exported} mcl_ functions")
endif()

set(configure_args -S ${MCL_SOURCE_DIR}/tests/install/consumer -B ${consumer} -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
    -DCMAKE_C_COMPILER=${C_COMPILER} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
    "-DCMAKE_C_FLAGS=${C_FLAGS}" "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}")
if(LAUNCHER)
  list(APPEND configure_args -DCMAKE_C_COMPILER_LAUNCHER=${LAUNCHER} -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run("configuring the consumer" ${CMAKE_COMMAND} ${configure_args})
run("building the consumer" ${CMAKE_COMMAND} --build ${consumer})

set(example ${MCL_SOURCE_DIR}/examples/hatchback/hatchback.mcl)
run("the C++ consumer" ${consumer}/consumer_cpp ${example})
set(cpp_output "${last_output}")
run("the consumer of both" ${consumer}/consumer_mixed ${example})
run("the C consumer" ${consumer}/consumer_c ${example})
set(c_output "${last_output}")
run("the consumer of the levels of detail" ${consumer}/consumer_lod ${example})
set(last_output "${c_output}")
if(NOT cpp_output STREQUAL last_output)
  message(FATAL_ERROR "install test: the C++ and the C consumer disagree:\n${cpp_output}\n${last_output}")
endif()
message(STATUS "install test: both consumers print: ${last_output}")
file(REMOVE_RECURSE ${WORK_DIR})
