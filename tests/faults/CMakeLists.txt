# Faults: kill -9 during a batch, a full disk, a read-only folder, plugins that throw, NaN samples.
add_library(test_fault_plugins MODULE fault_plugins.cpp)
target_link_libraries(test_fault_plugins PRIVATE glint)
set_target_properties(test_fault_plugins PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins)
foreach(_case KillDuringBatch FullAndReadOnlyDisk FailingPlugins)
  add_test(NAME faults.${_case} COMMAND ${Python3_EXECUTABLE} -m unittest -v fault_test.${_case}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(faults.${_case} PROPERTIES TIMEOUT 600 ENVIRONMENT
    "GLINT=$<TARGET_FILE:glint_app>;GLINT_FAULT_PLUGINS=${CMAKE_CURRENT_BINARY_DIR}/plugins")
endforeach()
# Twenty kills test process deaths, not memory: the sanitizer build leaves them out.
set_tests_properties(faults.KillDuringBatch PROPERTIES LABELS kill)
