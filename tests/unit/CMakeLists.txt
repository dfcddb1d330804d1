# Unit tests of the core and the built-in plugins, against analytic answers.
add_executable(glint_tests
  test_util.cpp document_test.cpp params_test.cpp plugin_test.cpp intersection_test.cpp
  optics_test.cpp acne_test.cpp render_test.cpp image_test.cpp sampling_test.cpp flat_shapes_test.cpp
  robustness_test.cpp torus_test.cpp polynomial_surface_test.cpp isosurface_test.cpp blob_test.cpp gltf_scene_test.cpp csg_test.cpp normals_test.cpp edge_cases_test.cpp subdiv_test.cpp
  differentials_test.cpp texture_test.cpp native_image_test.cpp camera_test.cpp shadow_grid_test.cpp
  flip_test.cpp)
add_dependencies(glint_tests glint_oiio)  # read_image loads it at run time
target_link_libraries(glint_tests PRIVATE glint GTest::gtest_main TBB::tbb)
add_dependencies(glint_tests camera_pinhole camera_thin_lens camera_orthographic shape_sphere shape_quadric shape_polynomial shape_mesh shape_plane shape_disc shape_box shape_torus shape_cylinder shape_cone shape_csg shape_polygon shape_instance shape_subdiv
                 material_phong material_mirror material_glass material_diffuse material_principled material_mix texture_checker texture_image light_point
                 light_directional light_spot integrator_whitted integrator_distributed test_plugin_wrong_abi test_plugin_not_a_plugin)
target_compile_definitions(glint_tests PRIVATE
  GLINT_TEST_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/bad_plugins")
gtest_discover_tests(glint_tests DISCOVERY_TIMEOUT 60)

# Two libraries that must be refused: one built against another plugin ABI, one not a plugin.
add_library(test_plugin_wrong_abi MODULE bad_plugins/wrong_abi.cpp)
add_library(test_plugin_not_a_plugin MODULE bad_plugins/not_a_plugin.cpp)
set_target_properties(test_plugin_wrong_abi test_plugin_not_a_plugin PROPERTIES
  PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bad_plugins)

# Bezier patches: the tessellation is tested directly as well as through the plugin.
target_sources(glint_tests PRIVATE bezier_patch_test.cpp ${PROJECT_SOURCE_DIR}/plugins/shapes/bezier_tessellation.cpp)
add_dependencies(glint_tests shape_bezier_patch)
target_compile_definitions(glint_tests PRIVATE GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Ear clipping (the text shape's caps) directly, and the text shape.
target_sources(glint_tests PRIVATE text_test.cpp ${PROJECT_SOURCE_DIR}/plugins/shapes/polygon_triangulation.cpp)
add_dependencies(glint_tests shape_text)

# Caustic photon mapping: the photon map, the light pass and the light_tracer integrator.
target_sources(glint_tests PRIVATE photon_map_test.cpp light_tracer_test.cpp)
add_dependencies(glint_tests integrator_light_tracer)

# The environment light: its 2D distribution, the lat-long mapping, sampling, escaped rays.
target_sources(glint_tests PRIVATE environment_test.cpp)
add_dependencies(glint_tests light_environment)

# The POV-Ray 3.7 front end: the language and the mapping of a scene.
target_sources(glint_tests PRIVATE pov_language_test.cpp pov_scene_test.cpp)

# The light-transport signature and the auto integrator.
target_sources(glint_tests PRIVATE signature_test.cpp)
add_dependencies(glint_tests integrator_auto)

# Path tracing and distributed ray tracing: furnaces, convergence rates, depth limits, motion blur.
target_sources(glint_tests PRIVATE path_test.cpp distributed_test.cpp motion_blur_test.cpp surface_emitter_test.cpp fog_test.cpp)
add_dependencies(glint_tests integrator_path integrator_distributed light_rect light_sphere light_environment)

# Procedural and solid textures, bump and normal maps.
target_sources(glint_tests PRIVATE procedural_texture_test.cpp pov_cell_pattern_test.cpp fractal_pattern_test.cpp ray_kind_test.cpp expression_test.cpp noise_test.cpp bump_test.cpp)
add_dependencies(glint_tests texture_stripes texture_grid texture_brick texture_noise texture_fbm texture_turbulence
                 texture_marble texture_wood texture_granite texture_hexagon texture_shape_patterns)

# Texture synthesis (texture optimisation), its cache and the synthesized texture plugin.
target_sources(glint_tests PRIVATE texture_synthesis_test.cpp)
add_dependencies(glint_tests texture_synthesized)

# Sampling against densities (chi-square): area lights, glossy lobes, the lens.
target_sources(glint_tests PRIVATE chi_square.cpp light_sampling_test.cpp lobe_sampling_test.cpp principled_test.cpp)
add_dependencies(glint_tests light_rect light_disc light_sphere)

# Files as hostile input: reads by type, size and scope; atomic, checked writes; the cache seal.
target_sources(glint_tests PRIVATE files_test.cpp)
