# Third-party dependencies, all from Debian 12's packages (tools/setup.sh installs them).
# Shared by the build and by the installed glintConfig.cmake, so an out-of-tree plugin sees the
# same targets. Three Debian CMake configs are broken; each workaround says which and why.
include(CMakeFindDependencyMacro)
find_package(PkgConfig REQUIRED)
find_dependency(embree 3)
find_dependency(TBB)
find_dependency(glm)
find_dependency(nlohmann_json 3)

# Debian's OpenImageIOConfig.cmake fails unless openimageio-tools (and Qt with it) is installed,
# and it lists /usr/include/opencv4 without depending on OpenCV; its pkg-config file is sound.
if(NOT TARGET PkgConfig::OIIO)
  pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET GLOBAL OpenImageIO>=2.4)
endif()

# Debian's OpenColorIOConfig.cmake computes its prefix wrongly; pkg-config is correct.
if(NOT TARGET PkgConfig::OCIO)
  pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET GLOBAL OpenColorIO>=2.1)
endif()

if(NOT TARGET TinyGLTF::TinyGLTF)
  find_dependency(TinyGLTF)
endif()
