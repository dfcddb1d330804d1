#include "glint/kits/texturing/image_mapping.h"

#include "glint/kits/texturing/pattern_params.h"

namespace glint {
namespace {

TextureWrap wrap_mode(const std::string& name) {
  if (name == "clamp") return TextureWrap::Clamp;
  if (name == "black") return TextureWrap::Black;
  if (name == "mirror") return TextureWrap::Mirror;
  return TextureWrap::Periodic;
}

}  // namespace

std::vector<ParamSpec> ImageMapping::params() {
  std::vector<ParamSpec> specs{
      {"wrap", ParamType::String, "periodic", "Outside [0, 1]: repeat, clamp to the edge, black, or mirror",
       {}, {"periodic", "clamp", "black", "mirror"}},
      {"filter", ParamType::Bool, true,
       "Filter over the ray differentials' footprint; off: the nearest texel of the full image"},
  };
  for (ParamSpec& s : uv_transform_params()) specs.push_back(std::move(s));
  return specs;
}

ImageMapping::ImageMapping(const Params& p)
    : uv_(get_uv_transform(p)), wrap_(wrap_mode(p.get_string("wrap"))), filter_(p.get_bool("filter")) {}

Color ImageMapping::lookup(const TextureFile& file, const Hit& hit) const {
  const Vec2 st = uv_.apply(hit.uv);
  Vec2 dx = uv_.linear(Vec2(hit.dudx, hit.dvdx)), dy = uv_.linear(Vec2(hit.dudy, hit.dvdy));
  if (!std::isfinite(st.x) || !std::isfinite(st.y)) return Color(0.0);
  // OpenImageIO reads past a tile for a non-finite footprint: filter nothing then.
  if (!std::isfinite(dx.x + dx.y + dy.x + dy.y)) dx = dy = Vec2(0.0);
  return TextureSystem::shared().texture(file, st.x, 1.0 - st.y, dx.x, -dx.y, dy.x, -dy.y, wrap_, filter_);
}

}  // namespace glint
