// How an image-backed texture (image, synthesized) reads its image at a hit: the uv transform
// the 2D patterns share, a wrap mode, and filtering over the ray differentials' footprint through
// the core TextureSystem. Images have t down; uv has v up.
#pragma once

#include "glint/contract/params.h"
#include "glint/contract/texture.h"
#include "glint/kits/texturing/filtered_pattern.h"
#include "glint/kits/texturing/texture_system.h"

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

// A texture that is one image file read through an ImageMapping; subclasses say which file
// (set_file in their constructor).
class MappedImageTexture : public Texture {
 public:
  explicit MappedImageTexture(const Params& p) : mapping_(p) {}
  Color evaluate(const Hit& hit) const override { return mapping_.lookup(*file_, hit); }

 protected:
  void set_file(const TextureFile& file) { file_ = &file; }

 private:
  ImageMapping mapping_;
  const TextureFile* file_ = nullptr;
};

}  // namespace glint
