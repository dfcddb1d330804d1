# libFuzzer targets for the scene front ends. Build with clang:
#   CXX=clang++ cmake -B build-fuzz -G Ninja -DGLINT_FUZZ=ON -DGLINT_SANITIZE=ON
# and run with tools/fuzz.sh.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GLINT_FUZZ needs clang (CXX=clang++)")
endif()
foreach(_target scene_fuzzer gltf_fuzzer pov_fuzzer)
  add_executable(${_target} ${_target}.cpp)
  target_link_libraries(${_target} PRIVATE glint)
  target_compile_options(${_target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${_target} PRIVATE -fsanitize=fuzzer)
  add_dependencies(${_target} camera_pinhole camera_thin_lens shape_sphere shape_quadric shape_mesh shape_plane shape_disc shape_box shape_torus shape_polygon material_phong
                   material_mirror material_glass texture_checker light_point light_directional integrator_whitted)
endforeach()
# A short run as a test: the seed corpus (every bundled scene) and then mutations, 30000
# executions in all: the same work on any machine (about a minute under the sanitizers).
add_test(NAME fuzz.scene COMMAND ${PROJECT_SOURCE_DIR}/tools/fuzz.sh $<TARGET_FILE:scene_fuzzer> 30000)
add_test(NAME fuzz.gltf COMMAND ${PROJECT_SOURCE_DIR}/tools/fuzz.sh $<TARGET_FILE:gltf_fuzzer> 30000)
# The POV-Ray front end, seeded with the bad-input cases and POV-Ray's bundled scenes (fewer
# runs: an input that includes the standard include files reads thousands of their tokens).
add_test(NAME fuzz.pov COMMAND ${PROJECT_SOURCE_DIR}/tools/fuzz.sh $<TARGET_FILE:pov_fuzzer> 3000)
set_tests_properties(fuzz.scene fuzz.gltf fuzz.pov PROPERTIES TIMEOUT 600 LABELS fuzz)
