# Test helpers without doctest, shared by test executables and the fuzz targets.
add_library(yagi_test_common STATIC comparable_ast.cpp)
target_include_directories(yagi_test_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(yagi_test_common PUBLIC yagi_core PRIVATE yagi_warnings)
