// glint's OpenImageIO module (render/image_library.h): the one part of glint that links
// OpenImageIO, loaded the first time an image is read or written in a format of its own.
#pragma once

#include "glint/render/image_library.h"

#include <OpenImageIO/imageio.h>

#include <memory>

namespace glint::oiio {

std::unique_ptr<TextureBackend> make_textures();

}  // namespace glint::oiio
