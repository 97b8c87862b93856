find_package(Boost REQUIRED COMPONENTS program_options)

# The core library every tool shares.
add_library(yagi_core STATIC
  src/syntax/syntax_tree.cpp
)
target_include_directories(yagi_core PUBLIC include)
target_link_libraries(yagi_core PUBLIC tree_sitter_yagi PRIVATE yagi_warnings)

add_executable(yagi
  src/cli/main.cpp
  src/cli/parse_command.cpp
)
target_link_libraries(yagi PRIVATE yagi_core Boost::program_options yagi_warnings)
