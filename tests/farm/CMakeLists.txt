# Partial renders, merging, resumable batches and the Dask farm driver.
foreach(_case BitExact MergeRefusals Resume Interrupt Farm)
  add_test(NAME farm.${_case} COMMAND ${Python3_EXECUTABLE} -m unittest -v farm_test.${_case}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(farm.${_case} PROPERTIES TIMEOUT 600 ENVIRONMENT "GLINT=$<TARGET_FILE:glint_app>")
endforeach()
