# An example system-interface plug-in (docs/system-interface.md, "Writing a plug-in"). It needs
# only the public header yagi/runtime/system_interface.hpp: a plug-in never links yagi itself.
add_library(yagi_example_plugin MODULE example_plugin.cpp)
target_include_directories(yagi_example_plugin PRIVATE ${PROJECT_SOURCE_DIR}/interpreter/include)
# Hidden by default: the factory is the library's only exported symbol.
set_target_properties(yagi_example_plugin PROPERTIES CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(yagi_example_plugin PRIVATE yagi_warnings)
