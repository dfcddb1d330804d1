// How an image-backed texture (image, synthesized) reads its image at a hit: the uv transform
// the 2D patterns share, a wrap mode, and filtering over the ray differentials' footprint through
// the core TextureSystem. Images have t down; uv has v up.
#pragma once

#include "glint/filtered_pattern.h"
#include "glint/params.h"
#include "glint/texture_system.h"

#include <vector>

namespace glint {

class ImageMapping {
 public:
  // wrap, uv_scale, uv_offset, uv_rotate and filter.
  static std::vector<ParamSpec> params();
  explicit ImageMapping(const Params& p);

  Color lookup(const TextureFile& file, const Hit& hit) const;

 private:
  UvTransform uv_;
  TextureWrap wrap_;
  bool filter_;
};

}  // namespace glint
