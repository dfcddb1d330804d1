// An image texture looked up through the core TextureSystem (OpenImageIO): MIP-mapped and
// anisotropically filtered over the pixel's footprint in uv (from ray differentials), with wrap
// modes and a uv transform. 8-bit images are sRGB unless the scene says otherwise.
#include "glint/image_mapping.h"
#include "glint/pattern_params.h"
#include "glint/plugin.h"

namespace glint {
namespace {

class ImageTexture final : public Texture {
 public:
  explicit ImageTexture(const Params& p) : mapping_(p) {
    const std::filesystem::path path = p.get_path("file");
    try {
      file_ = &TextureSystem::shared().open(path, p.get_string("colorspace"));
    } catch (const std::exception& e) {
      p.fail("file", e.what());
    }
  }

  Color evaluate(const Hit& hit) const override { return mapping_.lookup(*file_, hit); }

 private:
  ImageMapping mapping_;
  const TextureFile* file_ = nullptr;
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
                  "as stored) or a colour space of glint's OpenColorIO config"},
             }, ImageMapping::params())},
      [](const Params& p) { return std::make_unique<ImageTexture>(p); });
}
