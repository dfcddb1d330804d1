# Command-line tests: the glint program as a user runs it (batches, errors, plugins, output).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(_cli_env "GLINT=$<TARGET_FILE:glint_app>;GLINT_SOURCE_DIR=${PROJECT_SOURCE_DIR};GLINT_BUILD_DIR=${CMAKE_BINARY_DIR}")
foreach(_case Batch Errors Output Commands OutOfTreePlugin)
  add_test(NAME cli.${_case}
           COMMAND ${Python3_EXECUTABLE} -m unittest -v cli_test.${_case}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(cli.${_case} PROPERTIES ENVIRONMENT "${_cli_env}" TIMEOUT 300)
endforeach()
