// glint --version: what this build is and what it was built with, for bug reports and for
// telling apart the parts of two builds.
#include "cli.h"

#include <embree3/rtcore_config.h>
#include <OpenColorIO/OpenColorABI.h>
#include <OpenImageIO/oiioversion.h>

#include <cstdio>

namespace glint::cli {

std::string version_string() { return std::string(GLINT_VERSION) + " (git " + GLINT_GIT_REVISION + ")"; }

int version() {
  std::printf("glint %s (git %s)\nbuilt with Embree %s, OpenImageIO %s, OpenColorIO %s\n", GLINT_VERSION,
              GLINT_GIT_REVISION, RTC_VERSION_STRING, OIIO_VERSION_STRING, OCIO_VERSION_FULL_STR);
  return kExitOk;
}

}  // namespace glint::cli
