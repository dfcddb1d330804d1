// An image texture looked up through the core TextureSystem (OpenImageIO): MIP-mapped and
// anisotropically filtered over the pixel's footprint in uv (from ray differentials), with wrap
// modes and a uv transform. 8-bit images are sRGB unless the scene says otherwise.
#include "glint/contract/plugin.h"
#include "glint/kits/texturing/gltf_image.h"
#include "glint/kits/texturing/image_mapping.h"
#include "glint/kits/texturing/pattern_params.h"

namespace glint {
namespace {

class ImageTexture final : public MappedImageTexture {
 public:
  explicit ImageTexture(const Params& p) : MappedImageTexture(p), scale_(p.get_color("scale")) {
    const std::filesystem::path path = p.get_path("file");
    try {
      // An image stored inside a glTF file is read from glint's cache, where it is written once.
      const auto image = p.has("gltf_image") ? gltf_image_file(path, p.get_int("gltf_image")) : path;
      set_file(TextureSystem::shared().open(image, p.get_string("colorspace")));
    } catch (const std::exception& e) {
      if (p.has("gltf_image")) p.fail("gltf_image", e.what());
      p.fail("file", e.what());
    }
  }
  Color evaluate(const Hit& hit) const override { return MappedImageTexture::evaluate(hit) * scale_; }

 private:
  Color scale_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Texture>(
      Schema{"texture", "image",
             "An image file (PNG, JPEG, EXR, TIFF, HDR, ...) mapped by the surface's uv, filtered over the pixel "
             "footprint with MIP maps (OpenImageIO's TextureSystem).",
             with({
                 {"file", ParamType::Path, Default::required(), "The image; a maketx texture (glint maketx) loads fastest"},
                 {"colorspace", ParamType::String, "auto",
                  "What the pixels are: auto (integer images sRGB, float images linear), sRGB, linear, raw (data, "
                  "as stored) or a colour space of the OpenColorIO config in use ($OCIO or glint's own)"},
                 {"scale", ParamType::Color, 1.0, "Multiplies every texel (glTF's factors)", Range::non_negative()},
                 {"gltf_image", ParamType::Int, Default::none(),
                  "file is a glTF file: read its image of this index (stored inside it or beside it)",
                  Range::at_least(0)},
             }, ImageMapping::params())},
      [](const Params& p) { return std::make_unique<ImageTexture>(p); });
}
