# glint_add_plugin(NAME SOURCES...): one shared library per plugin, linked against libglint only,
# written to the plugin folder the loader searches. Used in-tree and by out-of-tree plugins
# (through find_package(glint)).
function(glint_add_plugin name)
  add_library(${name} MODULE ${ARGN})
  if(TARGET glint::glint)
    target_link_libraries(${name} PRIVATE glint::glint)
  else()
    target_link_libraries(${name} PRIVATE glint)
  endif()
  set_target_properties(${name} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                        VISIBILITY_INLINES_HIDDEN ON)
  if(GLINT_PLUGIN_OUTPUT_DIR)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${GLINT_PLUGIN_OUTPUT_DIR})
  endif()
  if(GLINT_PLUGIN_INSTALL_DIR)
    # In-tree plugins install where the installed libglint looks for them (lib/glint/plugins),
    # and find libglint two folders up.
    set_target_properties(${name} PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
    install(TARGETS ${name} LIBRARY DESTINATION ${GLINT_PLUGIN_INSTALL_DIR})
  endif()
endfunction()
