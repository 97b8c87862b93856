find_package(Boost REQUIRED COMPONENTS program_options)
find_package(nlohmann_json REQUIRED)

# The core library every tool shares: everything under src/ except the command line.
file(GLOB_RECURSE YAGI_CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER YAGI_CORE_SOURCES EXCLUDE REGEX "/src/cli/")
add_library(yagi_core STATIC ${YAGI_CORE_SOURCES})
target_include_directories(yagi_core PUBLIC include)
target_link_libraries(yagi_core PUBLIC tree_sitter_yagi PRIVATE yagi_warnings)

file(GLOB YAGI_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(yagi ${YAGI_CLI_SOURCES})
target_link_libraries(yagi PRIVATE yagi_core Boost::program_options nlohmann_json::nlohmann_json
  yagi_warnings)
