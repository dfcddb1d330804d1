add_executable(glint_app main.cpp cli.cpp render_command.cpp info_command.cpp compare_command.cpp
               plugins_command.cpp
               merge_command.cpp farm_command.cpp synth_command.cpp maketx_command.cpp convert_command.cpp
               render_plan.cpp)
set_target_properties(glint_app PROPERTIES OUTPUT_NAME glint INSTALL_RPATH "$ORIGIN/../lib")
target_link_libraries(glint_app PRIVATE glint TBB::tbb)
target_compile_options(glint_app PRIVATE -Wall -Wextra)
install(TARGETS glint_app RUNTIME DESTINATION bin)

# The farm driver `glint farm` runs, found beside libglint in share/glint.
configure_file(${PROJECT_SOURCE_DIR}/tools/farm.py ${CMAKE_BINARY_DIR}/share/glint/farm.py COPYONLY)
install(FILES ${PROJECT_SOURCE_DIR}/tools/farm.py DESTINATION share/glint)
