find_package(Boost REQUIRED COMPONENTS program_options)
find_package(nlohmann_json REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)

# The core library every tool shares: syntax, AST, includes, semantic model, diagnostics.
file(GLOB_RECURSE YAGI_CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER YAGI_CORE_SOURCES EXCLUDE REGEX "/src/(cli|runtime)/")
add_library(yagi_core STATIC ${YAGI_CORE_SOURCES})
target_include_directories(yagi_core PUBLIC include)
target_link_libraries(yagi_core PUBLIC tree_sitter_yagi PRIVATE yagi_warnings)

# Helpers the backends share with system-interface plug-ins built in this tree (the ROS
# plug-in): JSON errors with their path, signal templates. Position independent, so a
# plug-in can link it.
set(YAGI_BACKEND_SUPPORT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/runtime/backends/json_support.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/runtime/backends/signal_template.cpp)
add_library(yagi_backend_support STATIC ${YAGI_BACKEND_SUPPORT_SOURCES})
target_include_directories(yagi_backend_support PUBLIC include src/runtime/backends)
target_link_libraries(yagi_backend_support PUBLIC nlohmann_json::nlohmann_json
  PRIVATE yagi_warnings)
set_target_properties(yagi_backend_support PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# Execution: state, SQLite store, online interpreter, search, system interfaces.
file(GLOB_RECURSE YAGI_RUNTIME_SOURCES CONFIGURE_DEPENDS src/runtime/*.cpp)
list(REMOVE_ITEM YAGI_RUNTIME_SOURCES ${YAGI_BACKEND_SUPPORT_SOURCES})
add_library(yagi_runtime STATIC ${YAGI_RUNTIME_SOURCES})
target_link_libraries(yagi_runtime PUBLIC yagi_core PRIVATE yagi_backend_support SQLite::SQLite3
  nlohmann_json::nlohmann_json Threads::Threads ${CMAKE_DL_LIBS} yagi_warnings)

# libedit (BSD licence) is the console's line editor.
pkg_check_modules(LIBEDIT REQUIRED IMPORTED_TARGET libedit)

file(GLOB YAGI_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(yagi ${YAGI_CLI_SOURCES})
target_link_libraries(yagi PRIVATE yagi_runtime yagi_core Boost::program_options
  nlohmann_json::nlohmann_json PkgConfig::LIBEDIT yagi_warnings)
add_subdirectory(plugins/example)
add_subdirectory(plugins/ros)
