add_executable(glint_app main.cpp cli.cpp render_command.cpp info_command.cpp compare_command.cpp
               plugins_command.cpp
               merge_command.cpp farm_command.cpp synth_command.cpp maketx_command.cpp convert_command.cpp
               render_plan.cpp version_command.cpp interrupt.cpp interrupted_render.cpp log.cpp)
set_target_properties(glint_app PROPERTIES OUTPUT_NAME glint INSTALL_RPATH "$ORIGIN/../lib")
target_link_libraries(glint_app PRIVATE glint TBB::tbb)
add_dependencies(glint_app glint_oiio)  # loaded at run time, not linked
# --version names the commit it was configured at ("unknown" outside a git checkout) and the
# library versions it was compiled against.
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} rev-parse --short=12 HEAD OUTPUT_VARIABLE _revision
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _git_failed)
if(_git_failed OR NOT _revision)
  set(_revision unknown)
endif()
set_source_files_properties(version_command.cpp PROPERTIES COMPILE_DEFINITIONS
                            "GLINT_VERSION=\"${PROJECT_VERSION}\";GLINT_GIT_REVISION=\"${_revision}\"")
target_include_directories(glint_app PRIVATE $<TARGET_PROPERTY:embree,INTERFACE_INCLUDE_DIRECTORIES>
                           $<TARGET_PROPERTY:PkgConfig::OIIO,INTERFACE_INCLUDE_DIRECTORIES>
                           $<TARGET_PROPERTY:PkgConfig::OCIO,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_options(glint_app PRIVATE -Wall -Wextra)
install(TARGETS glint_app RUNTIME DESTINATION bin)

# The farm driver `glint farm` runs, found beside libglint in share/glint.
configure_file(${PROJECT_SOURCE_DIR}/tools/farm.py ${CMAKE_BINARY_DIR}/share/glint/farm.py COPYONLY)
install(FILES ${PROJECT_SOURCE_DIR}/tools/farm.py DESTINATION share/glint)
