# yagi-fmt: the formatter library (shared with the language server) and its command.

find_package(tomlplusplus REQUIRED)
find_package(Boost REQUIRED COMPONENTS program_options)

file(GLOB YAGI_FORMAT_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(yagi_format STATIC ${YAGI_FORMAT_SOURCES})
target_include_directories(yagi_format PUBLIC include)
target_link_libraries(yagi_format PUBLIC yagi_core PRIVATE tomlplusplus::tomlplusplus
  yagi_warnings)

file(GLOB YAGI_FMT_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(yagi-fmt ${YAGI_FMT_CLI_SOURCES})
target_link_libraries(yagi-fmt PRIVATE yagi_format Boost::program_options yagi_warnings)
