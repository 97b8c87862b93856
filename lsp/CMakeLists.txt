# yagi-lsp: the language server. Two libraries, layered: the protocol (JSON-RPC over stdio,
# lifecycle, dispatch, cancellation; knows nothing of YAGI) and the server (documents,
# diagnostics and features mapped onto the core, the formatter and the linter).

find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

file(GLOB YAGI_LSP_PROTOCOL_SOURCES CONFIGURE_DEPENDS src/protocol/*.cpp)
add_library(yagi_lsp_protocol STATIC ${YAGI_LSP_PROTOCOL_SOURCES})
target_include_directories(yagi_lsp_protocol PUBLIC src)
target_link_libraries(yagi_lsp_protocol PUBLIC nlohmann_json::nlohmann_json PRIVATE yagi_warnings)

file(GLOB YAGI_LSP_SERVER_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(REMOVE_ITEM YAGI_LSP_SERVER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
add_library(yagi_lsp_server STATIC ${YAGI_LSP_SERVER_SOURCES})
target_include_directories(yagi_lsp_server PUBLIC src)
target_link_libraries(yagi_lsp_server PUBLIC yagi_lsp_protocol yagi_runtime yagi_core yagi_lint yagi_format
  Threads::Threads PRIVATE yagi_warnings)
# The repository's docs/ is the default target of diagnostics' codeDescription links.
target_compile_definitions(yagi_lsp_server PRIVATE YAGI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(yagi-lsp src/main.cpp)
target_link_libraries(yagi-lsp PRIVATE yagi_lsp_server yagi_warnings)
