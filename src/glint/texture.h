// A texture gives a colour at a hit. Scalar parameters read the texture's first channel.
#pragma once

#include "glint/object.h"
#include "glint/ray.h"

namespace glint {

class Texture : public Object {
 public:
  static constexpr PluginKind kKind = PluginKind::Texture;
  virtual Color evaluate(const Hit& hit) const = 0;
  virtual bool is_constant() const { return false; }
};

class ConstantTexture final : public Texture {
 public:
  explicit ConstantTexture(const Color& c) : color_(c) {}
  Color evaluate(const Hit&) const override { return color_; }
  bool is_constant() const override { return true; }
  const Color& color() const { return color_; }

 private:
  Color color_;
};

}  // namespace glint
