# Command-line tests: the glint program as a user runs it (batches, errors, plugins, output).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(_cli_env "GLINT=$<TARGET_FILE:glint_app>;GLINT_SOURCE_DIR=${PROJECT_SOURCE_DIR};GLINT_BUILD_DIR=${CMAKE_BINARY_DIR}")
foreach(_case Batch Errors Output Commands OutOfTreePlugin Install Gltf Synth)
  add_test(NAME cli.${_case}
           COMMAND ${Python3_EXECUTABLE} -m unittest -v cli_test.${_case}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(cli.${_case} PROPERTIES ENVIRONMENT "${_cli_env}" TIMEOUT 300)
endforeach()

# Every bundled scene renders (small, so this also runs quickly under the sanitizers).
add_test(NAME render.bundled_scenes
         COMMAND glint_app render ${PROJECT_SOURCE_DIR}/scenes -o ${CMAKE_CURRENT_BINARY_DIR}/bundled
                 --resolution 96x72 --spp 2 --quiet)
set_tests_properties(render.bundled_scenes PROPERTIES TIMEOUT 600)

# A ray tree that would branch 2^64 times ends within the per-sample ray budget (the time limit
# fails the test if it does not).
add_test(NAME render.ray_tree_budget
         COMMAND glint_app render ${CMAKE_CURRENT_SOURCE_DIR}/scenes/ray_tree_explosion.json
                 -o ${CMAKE_CURRENT_BINARY_DIR}/budget --quiet)
set_tests_properties(render.ray_tree_budget PROPERTIES TIMEOUT 120)

# The light-transport signature: glint info, the warning for missed paths, the auto integrator.
add_test(NAME cli.Signature COMMAND ${Python3_EXECUTABLE} -m unittest -v signature_cli_test
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli.Signature PROPERTIES ENVIRONMENT "${_cli_env}" TIMEOUT 300)

# Colour under a studio OpenColorIO config (scene_linear ACEScg), made with PyOpenColorIO.
add_test(NAME cli.StudioColour COMMAND ${Python3_EXECUTABLE} -m unittest -v studio_colour_test
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli.StudioColour PROPERTIES ENVIRONMENT "${_cli_env}" TIMEOUT 300)

# Hostile input and faults: the read scope, non-files, failing writes, planted links, collisions.
foreach(_case ReadScope NotFiles Writes Collisions Compare Meaning Messages)
  add_test(NAME hostile.${_case} COMMAND ${Python3_EXECUTABLE} -m unittest -v hostile_test.${_case}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(hostile.${_case} PROPERTIES ENVIRONMENT "${_cli_env}" TIMEOUT 300)
endforeach()
