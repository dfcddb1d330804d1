add_subdirectory(glint)
add_subdirectory(app)
