# libglint: the core, and the only library plugins link against.
add_library(glint SHARED
  accel.cpp builder.cpp color.cpp differentials.cpp distribution.cpp document.cpp film.cpp film_parts.cpp gltf_scene.cpp image_io.cpp material.cpp
  area_light.cpp mesh_data.cpp microfacet.cpp
  params.cpp photon_map.cpp photon_tracing.cpp plugin.cpp polynomial.cpp ray.cpp render.cpp sampling.cpp scene.cpp shape.cpp transform.cpp transform_motion.cpp
  signature.cpp texture_system.cpp triangle_mesh.cpp whitted_shading.cpp image_mapping.cpp)
add_library(glint::glint ALIAS glint)
target_include_directories(glint PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:include>)
target_link_libraries(glint
  PUBLIC glm::glm nlohmann_json::nlohmann_json
  PRIVATE embree TBB::tbb PkgConfig::OIIO PkgConfig::OCIO TinyGLTF::TinyGLTF ${CMAKE_DL_LIBS})
target_compile_options(glint PRIVATE -Wall -Wextra)
set_target_properties(glint PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
# Procedural and solid textures, bump and normal maps: what texture plugins and materials share.
target_sources(glint PRIVATE bump.cpp color_map.cpp filtered_pattern.cpp noise.cpp pattern_params.cpp)
# Texture synthesis from an example (texture optimisation) and its on-disk cache.
target_sources(glint PRIVATE texture_synthesis.cpp synthesis_cache.cpp)

# Data the library finds beside itself: share/glint/ocio/config.ocio.
set(GLINT_DATA_DIR ${CMAKE_BINARY_DIR}/share/glint)
configure_file(ocio/config.ocio ${GLINT_DATA_DIR}/ocio/config.ocio COPYONLY)

# find_package(glint) from the build tree (out-of-tree plugins, tests) and from an install.
include(CMakePackageConfigHelpers)
export(TARGETS glint NAMESPACE glint:: FILE ${CMAKE_BINARY_DIR}/glintTargets.cmake)
configure_file(${PROJECT_SOURCE_DIR}/cmake/glintConfig.cmake.in ${CMAKE_BINARY_DIR}/glintConfig.cmake @ONLY)
file(COPY ${PROJECT_SOURCE_DIR}/cmake/GlintPlugin.cmake DESTINATION ${CMAKE_BINARY_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/glintConfigVersion.cmake COMPATIBILITY SameMajorVersion)

install(TARGETS glint EXPORT glintTargets LIBRARY DESTINATION lib)
install(DIRECTORY ./ DESTINATION include/glint FILES_MATCHING PATTERN "*.h")
install(FILES ocio/config.ocio DESTINATION share/glint/ocio)
install(EXPORT glintTargets NAMESPACE glint:: DESTINATION lib/cmake/glint)
install(FILES ${CMAKE_BINARY_DIR}/glintConfig.cmake ${CMAKE_BINARY_DIR}/glintConfigVersion.cmake
        ${PROJECT_SOURCE_DIR}/cmake/GlintPlugin.cmake DESTINATION lib/cmake/glint)
