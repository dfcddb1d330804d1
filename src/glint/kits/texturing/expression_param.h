// What the plugins that take an expression (the function texture, the isosurface shape) share:
// reading "expression" over x, y, z with "inputs" textures, the error naming the character where
// it stops, and the inputs read at the point the expression names.
#pragma once

#include "glint/contract/params.h"
#include "glint/contract/texture.h"
#include "glint/math/expression.h"

#include <memory>
#include <vector>

namespace glint {

// The "inputs" textures, none when the scene gives none.
std::vector<std::shared_ptr<const Texture>> get_expression_inputs(const Params& p);
// "expression" compiled over x, y, z; a bad one fails at its parameter.
Expression get_expression(const Params& p, int inputs);

// input(i, c, x, y, z): texture i evaluated at a hit moved to (x, y, z) in object space.
class TextureInputs final : public ExpressionInputs {
 public:
  TextureInputs(const std::vector<std::shared_ptr<const Texture>>& textures, const Hit& hit)
      : textures_(textures), hit_(hit) {}
  double input(int index, int channel, const Vec3& p) const override;

 private:
  const std::vector<std::shared_ptr<const Texture>>& textures_;
  const Hit& hit_;
};

}  // namespace glint
