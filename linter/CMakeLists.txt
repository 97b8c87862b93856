# yagi-lint: the rule registry and lint pipeline as a library (the language server links it
# too), and the command-line tool.

find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPLUSPLUS REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(nlohmann_json REQUIRED)

file(GLOB YAGI_LINT_SOURCES CONFIGURE_DEPENDS src/*.cpp src/rules/*.cpp)
add_library(yagi_lint STATIC ${YAGI_LINT_SOURCES})
target_include_directories(yagi_lint PUBLIC include)
target_link_libraries(yagi_lint PUBLIC yagi_core PRIVATE PkgConfig::TOMLPLUSPLUS yagi_warnings)

file(GLOB YAGI_LINT_CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
add_executable(yagi-lint ${YAGI_LINT_CLI_SOURCES})
target_link_libraries(yagi-lint PRIVATE yagi_lint yagi_core Boost::program_options
  nlohmann_json::nlohmann_json yagi_warnings)
