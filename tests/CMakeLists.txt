find_package(GTest REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
include(GoogleTest)

add_subdirectory(unit)
add_subdirectory(cli)
add_subdirectory(faults)
add_subdirectory(farm)
if(GLINT_FUZZ)
  add_subdirectory(fuzz)
endif()

# Instancing: 10,000 placements of a 100k-triangle mesh in about one copy's memory.
add_test(NAME instances.memory
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/instances/instance_memory.py
                 --glint $<TARGET_FILE:glint_app> --copies 10000 --limit 1.25)
set_tests_properties(instances.memory PROPERTIES TIMEOUT 300)

# The corpus of broken inputs: every one must fail with its exact message and exit status 2.
add_test(NAME bad_input_corpus COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bad/run_corpus.py)
set_tests_properties(bad_input_corpus PROPERTIES TIMEOUT 1200 ENVIRONMENT
  "GLINT=$<TARGET_FILE:glint_app>;GLINT_BAD_PLUGINS=${CMAKE_BINARY_DIR}/tests/unit/bad_plugins")

# glint against POV-Ray 3.7 on scenes both can render (tests/pov/README.md).
find_program(POVRAY povray)
if(POVRAY)
  foreach(_scene scenes/whitted scenes/quadrics scenes/gltf_mesh tests/pov/scenes/transforms
                 tests/pov/scenes/materials tests/pov/scenes/meshes tests/pov/scenes/shadowless
                 tests/pov/scenes/absorption tests/pov/scenes/flat_shapes
                 tests/pov/scenes/teapot_grid scenes/csg_box_minus_sphere scenes/csg_lens
                 scenes/csg_hollow_glass scenes/torus tests/pov/scenes/csg_operations tests/pov/scenes/brick
                 tests/pov/scenes/no_shadow tests/pov/scenes/spot_instances_uv
                 tests/pov/scenes/gradient tests/pov/scenes/sky_gradient tests/pov/scenes/csg_clip)
    get_filename_component(_name ${_scene} NAME)
    add_test(NAME pov.${_name}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/pov/compare_pov.py --glint $<TARGET_FILE:glint_app>
                     --scene ${PROJECT_SOURCE_DIR}/${_scene}.json --threshold 0.0005 --resolution 160x120)
    # teapot_grid reads the bundled teapot from scenes/, outside its own folder.
    set_tests_properties(pov.${_name} PROPERTIES LABELS pov TIMEOUT 300
                         ENVIRONMENT "GLINT_ALLOW_PATH=${PROJECT_SOURCE_DIR}/scenes")
  endforeach()
  # Solid noise patterns: glint's noise is not POV-Ray's point by point, so their statistics.
  add_test(NAME pov.pattern_statistics
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/pov/pattern_statistics.py --glint $<TARGET_FILE:glint_app>)
  set_tests_properties(pov.pattern_statistics PROPERTIES LABELS pov TIMEOUT 300)
  # POV-Ray's own bundled scenes (povray-examples) read from their .pov files: a fixed subset
  # against thresholds, and the whole corpus behind "slow" (tools/pov_corpus.py, docs/pov_corpus.md).
  set(_examples /usr/share/doc/povray/examples)
  add_test(NAME pov.corpus_subset
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/pov_corpus.py --glint $<TARGET_FILE:glint_app>
                   --scenes ${_examples} --check ${CMAKE_CURRENT_SOURCE_DIR}/pov/corpus_thresholds.json
                   -o ${CMAKE_CURRENT_BINARY_DIR}/pov_corpus_subset)
  set_tests_properties(pov.corpus_subset PROPERTIES LABELS pov TIMEOUT 900)
  # .pov scenes written to check one feature of the importer against POV-Ray, exactly.
  add_test(NAME pov.imports
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/pov_corpus.py --glint $<TARGET_FILE:glint_app>
                   --scenes ${CMAKE_CURRENT_SOURCE_DIR}/pov/imports --check ${CMAKE_CURRENT_SOURCE_DIR}/pov/imports/thresholds.json
                   -o ${CMAKE_CURRENT_BINARY_DIR}/pov_imports)
  set_tests_properties(pov.imports PROPERTIES LABELS pov TIMEOUT 300)
  add_test(NAME pov.corpus_all
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/pov_corpus.py --glint $<TARGET_FILE:glint_app>
                   --scenes ${_examples} -o ${CMAKE_CURRENT_BINARY_DIR}/pov_corpus_all)
  set_tests_properties(pov.corpus_all PROPERTIES LABELS "pov;slow" TIMEOUT 7200)
else()
  message(WARNING "povray not found: the POV-Ray comparison tests are left out (tools/setup.sh installs it)")
endif()

# The POV-Ray exporter against glint's schemas: nothing it exports is missing from them, nothing
# else is dropped in silence (tests/pov/export_coverage_test.py). It needs no POV-Ray.
add_test(NAME pov.export_coverage COMMAND ${Python3_EXECUTABLE} -m unittest -v export_coverage_test
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/pov)
set_tests_properties(pov.export_coverage PROPERTIES TIMEOUT 600 ENVIRONMENT "GLINT=$<TARGET_FILE:glint_app>")
# The corpus runner's own logic (refusal parsing, the histogram, reports, thresholds).
add_test(NAME pov.corpus_runner COMMAND ${Python3_EXECUTABLE} -m unittest -v pov_corpus_test
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/pov)

# glint's path integrator against Mitsuba 3 on Lambertian, mirror and glass surfaces with a point
# and an area light (tools/compare_mitsuba.py); skipped where mitsuba is not installed
# (tools/requirements-mitsuba.txt).
add_test(NAME mitsuba.cross_check
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/compare_mitsuba.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/mitsuba/scenes/cross_check.json --glint $<TARGET_FILE:glint_app>
                 --spp 256 --threshold 0.004)
set_tests_properties(mitsuba.cross_check PROPERTIES LABELS slow SKIP_RETURN_CODE 77 TIMEOUT 900)
# The bundled Cornell box (diffuse interreflection, which auto path traces) against Mitsuba's path
# tracer: bias in linear RMSE once both renderers' noise is taken out (docs/principled.md).
add_test(NAME mitsuba.cornell_box
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/compare_mitsuba.py
                 ${PROJECT_SOURCE_DIR}/scenes/cornell_box.json --glint $<TARGET_FILE:glint_app>
                 --spp 256 --resolution 128x128 --max-depth 16 --threshold 0.006)
set_tests_properties(mitsuba.cornell_box PROPERTIES LABELS slow SKIP_RETURN_CODE 77 TIMEOUT 900)
# The same box lit by its lamp as an emitting mesh (one-sided, as Mitsuba's area emitter): area
# sampling of emitting surfaces and the MIS weights of the rays that meet them.
add_test(NAME mitsuba.emitting_mesh
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/compare_mitsuba.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/mitsuba/scenes/cornell_lamp.json --glint $<TARGET_FILE:glint_app>
                 --spp 256 --resolution 128x128 --max-depth 16 --threshold 0.006)
set_tests_properties(mitsuba.emitting_mesh PROPERTIES LABELS slow SKIP_RETURN_CODE 77 TIMEOUT 900)
# Real glTF assets against Blender's Cycles (tests/cycles/run_assets.py): skipped without Blender.
add_test(NAME cycles.assets COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cycles/run_assets.py)
set_tests_properties(cycles.assets PROPERTIES LABELS slow SKIP_RETURN_CODE 77 TIMEOUT 1800
                     ENVIRONMENT "GLINT=$<TARGET_FILE:glint_app>")
