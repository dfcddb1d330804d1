// A texture gives a colour at a hit. Scalar parameters read the texture's first channel.
#pragma once

#include "glint/contract/object.h"
#include "glint/contract/ray.h"

namespace glint {

class Texture : public Object {
 public:
  static constexpr PluginKind kKind = PluginKind::Texture;
  virtual Color evaluate(const Hit& hit) const = 0;
};

class ConstantTexture final : public Texture {
 public:
  explicit ConstantTexture(const Color& c) : color_(c) {}
  Color evaluate(const Hit&) const override { return color_; }
  const Color& color() const { return color_; }

 private:
  Color color_;
};

}  // namespace glint
