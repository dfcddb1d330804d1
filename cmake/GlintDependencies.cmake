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

# OpenEXR and libpng: the EXR and PNG files glint writes and reads without OpenImageIO.
find_dependency(OpenEXR 3)
find_dependency(PNG)

if(NOT TARGET TinyGLTF::TinyGLTF)
  find_dependency(TinyGLTF)
endif()

# OpenSubdiv 3.5 (Far and Sdc, for the subdiv plugin only). Debian's OpenSubdivConfig.cmake names
# a static libosdCPU.a that libosd-dev does not ship, so find_package(OpenSubdiv) fails: find the
# header and the shared library directly. 3.5 is the first with PrimvarRefinerReal<double>.
if(NOT TARGET OpenSubdiv::osdCPU)
  find_path(OPENSUBDIV_INCLUDE_DIR opensubdiv/far/topologyRefinerFactory.h)
  find_library(OPENSUBDIV_CPU_LIBRARY osdCPU)
  if(NOT OPENSUBDIV_INCLUDE_DIR OR NOT OPENSUBDIV_CPU_LIBRARY)
    message(FATAL_ERROR "OpenSubdiv 3.5 not found (opensubdiv/far/topologyRefinerFactory.h and libosdCPU): "
                        "install Debian's libosd-dev (tools/setup.sh does), or set OPENSUBDIV_INCLUDE_DIR and "
                        "OPENSUBDIV_CPU_LIBRARY")
  endif()
  file(STRINGS ${OPENSUBDIV_INCLUDE_DIR}/opensubdiv/version.h _osd_version REGEX "define OPENSUBDIV_VERSION_NUMBER")
  string(REGEX MATCH "[0-9]+" _osd_version "${_osd_version}")
  if(_osd_version LESS 30500)
    message(FATAL_ERROR "OpenSubdiv ${_osd_version} in ${OPENSUBDIV_INCLUDE_DIR} is older than 3.5 (30500)")
  endif()
  add_library(OpenSubdiv::osdCPU SHARED IMPORTED GLOBAL)
  set_target_properties(OpenSubdiv::osdCPU PROPERTIES IMPORTED_LOCATION ${OPENSUBDIV_CPU_LIBRARY}
                        INTERFACE_INCLUDE_DIRECTORIES ${OPENSUBDIV_INCLUDE_DIR})
endif()
