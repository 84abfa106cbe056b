# mcl_lsp: the language server as a library (stream reader, workspace, the typed server in
# src/server, and the protocol layer in src/protocol: JSON-RPC, JSON conversion, method table),
# and the mcl-lsp program that serves it over stdio.
file(GLOB MCL_LSP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/protocol/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/server/*.cpp)
add_library(mcl_lsp STATIC ${MCL_LSP_SOURCES})
target_include_directories(mcl_lsp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mcl_lsp PUBLIC mcl_project mcl_lang nlohmann_json::nlohmann_json Threads::Threads PRIVATE mcl_warnings)

add_executable(mcl-lsp ${CMAKE_CURRENT_SOURCE_DIR}/tools/mcl-lsp.cpp)
target_link_libraries(mcl-lsp PRIVATE mcl_lsp mcl_engine mcl_project mcl_warnings mcl_tool_linking)
