# libglint: the core, and the only library plugins link against. Its folders are its layers, from
# the bottom up (docs/architecture.md): each includes only the ones listed before it.
add_library(glint SHARED
  # Maths and sampling: vectors, transforms, polynomials, distributions, noise, optics.
  math/color_map.cpp math/distribution.cpp math/expression.cpp math/microfacet.cpp math/microfacet_albedo.cpp math/noise.cpp math/polynomial.cpp
  math/sampling.cpp math/transform.cpp math/transform_motion.cpp
  # The contract: the interfaces plugins implement, Params and schemas, the registry.
  contract/differentials.cpp contract/document.cpp contract/files.cpp contract/material.cpp contract/params.cpp
  contract/plugin.cpp contract/ray.cpp contract/shape.cpp contract/suggestion.cpp
  # Rendering: scene, Embree acceleration, film and parts, the tile loop, image output, colour.
  render/accel.cpp render/color.cpp render/exr_file.cpp render/film.cpp render/film_parts.cpp
  render/flip.cpp render/image_io.cpp render/image_library.cpp render/png_file.cpp render/ray_counts.cpp render/render.cpp render/fog.cpp render/scene.cpp render/signature.cpp
  # Kits for families of plugins.
  kits/shading/area_light.cpp kits/shading/photon_map.cpp kits/shading/photon_tracing.cpp
  kits/shading/shadow_grid.cpp kits/shading/surface_emitter.cpp kits/shading/whitted_shading.cpp
  kits/texturing/bump.cpp kits/texturing/file_cache.cpp kits/texturing/filtered_pattern.cpp kits/texturing/gltf_image.cpp
  kits/texturing/expression_param.cpp kits/texturing/image_mapping.cpp
  kits/texturing/pattern_params.cpp kits/texturing/solid_pattern.cpp
  kits/texturing/synthesis_cache.cpp
  kits/texturing/texture_synthesis.cpp kits/texturing/texture_system.cpp
  kits/geometry/mesh_data.cpp kits/geometry/triangle_mesh.cpp
  # Front ends: scene files (glint JSON, glTF) to plugin nodes, and the one builder.
  frontend/builder.cpp frontend/gltf_scene.cpp frontend/resolve.cpp
  # The POV-Ray 3.7 scene language: tokens, the running language, scene items, the writer.
  frontend/pov/pov_lexer.cpp frontend/pov/pov_language.cpp frontend/pov/pov_expressions.cpp
  frontend/pov/pov_blob.cpp frontend/pov/pov_file_io.cpp frontend/pov/pov_functions.cpp frontend/pov/pov_lathe.cpp frontend/pov/pov_objects.cpp frontend/pov/pov_prism.cpp frontend/pov/pov_textures.cpp frontend/pov/pov_scene_items.cpp
  frontend/pov/pov_scene_writer.cpp)
add_library(glint::glint ALIAS glint)
target_include_directories(glint PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:include>)
target_link_libraries(glint
  PUBLIC glm::glm nlohmann_json::nlohmann_json
  PRIVATE embree TBB::tbb OpenEXR::OpenEXR PNG::PNG PkgConfig::OCIO TinyGLTF::TinyGLTF ${CMAKE_DL_LIBS})
target_compile_options(glint PRIVATE -Wall -Wextra)
set_target_properties(glint PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

# OpenImageIO, in a module of its own that libglint loads on first use (render/image_library.h):
# a render that reads no image and writes EXR or PNG never binds OpenImageIO's many libraries.
add_library(glint_oiio MODULE oiio/oiio_images.cpp oiio/oiio_textures.cpp)
target_link_libraries(glint_oiio PRIVATE glint PkgConfig::OIIO)
target_compile_options(glint_oiio PRIVATE -Wall -Wextra)
set_target_properties(glint_oiio PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/glint
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON INSTALL_RPATH "$ORIGIN/..")
install(TARGETS glint_oiio LIBRARY DESTINATION lib/glint)

# Data the library finds beside itself: share/glint/ocio/config.ocio.
set(GLINT_DATA_DIR ${CMAKE_BINARY_DIR}/share/glint)
configure_file(render/ocio/config.ocio ${GLINT_DATA_DIR}/ocio/config.ocio COPYONLY)

# find_package(glint) from the build tree (out-of-tree plugins, tests) and from an install.
include(CMakePackageConfigHelpers)
export(TARGETS glint NAMESPACE glint:: FILE ${CMAKE_BINARY_DIR}/glintTargets.cmake)
configure_file(${PROJECT_SOURCE_DIR}/cmake/glintConfig.cmake.in ${CMAKE_BINARY_DIR}/glintConfig.cmake @ONLY)
file(COPY ${PROJECT_SOURCE_DIR}/cmake/GlintPlugin.cmake DESTINATION ${CMAKE_BINARY_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/glintConfigVersion.cmake COMPATIBILITY SameMajorVersion)

# Installed: what a plugin may include (maths, the contract, rendering and the kits), all guarded
# by the plugin ABI number. The front ends are the core's own business and stay out.
install(TARGETS glint EXPORT glintTargets LIBRARY DESTINATION lib)
foreach(layer math contract render kits)
  install(DIRECTORY ${layer}/ DESTINATION include/glint/${layer} FILES_MATCHING PATTERN "*.h")
endforeach()
install(FILES render/ocio/config.ocio DESTINATION share/glint/ocio)
install(EXPORT glintTargets NAMESPACE glint:: DESTINATION lib/cmake/glint)
install(FILES ${CMAKE_BINARY_DIR}/glintConfig.cmake ${CMAKE_BINARY_DIR}/glintConfigVersion.cmake
        ${PROJECT_SOURCE_DIR}/cmake/GlintPlugin.cmake DESTINATION lib/cmake/glint)
