find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(unit)
add_subdirectory(cli)
if(GLINT_FUZZ)
  add_subdirectory(fuzz)
endif()

# The corpus of broken inputs: every one must fail with its exact message and exit status 2.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME bad_input_corpus COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bad/run_corpus.py)
set_tests_properties(bad_input_corpus PROPERTIES TIMEOUT 600 ENVIRONMENT
  "GLINT=$<TARGET_FILE:glint_app>;GLINT_BAD_PLUGINS=${CMAKE_BINARY_DIR}/tests/unit/bad_plugins")
