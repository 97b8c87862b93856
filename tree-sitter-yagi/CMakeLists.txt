# The generated parser as a static library. It is compiled against the parser.h that the
# generator wrote beside it and linked against Debian's tree-sitter runtime (ABI 14).
add_library(tree_sitter_yagi STATIC src/parser.c src/scanner.c)
target_include_directories(tree_sitter_yagi PRIVATE src)
target_include_directories(tree_sitter_yagi INTERFACE include)
target_compile_options(tree_sitter_yagi PRIVATE -w)
set_target_properties(tree_sitter_yagi PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(tree_sitter_yagi PUBLIC PkgConfig::TREE_SITTER)
