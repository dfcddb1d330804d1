#include "glint/kits/texturing/expression_param.h"

namespace glint {

std::vector<std::shared_ptr<const Texture>> get_expression_inputs(const Params& p) {
  return p.has("inputs") ? p.get_textures("inputs") : std::vector<std::shared_ptr<const Texture>>{};
}

Expression get_expression(const Params& p, int inputs) {
  try {
    return Expression(p.get_string("expression"), {"x", "y", "z"}, inputs);
  } catch (const ExpressionError& e) {
    p.fail("expression", std::string(e.what()) + " (at character " + std::to_string(e.offset() + 1) + ")");
  }
}

double TextureInputs::input(int index, int channel, const Vec3& p) const {
  Hit at = hit_;
  at.p_object = p;
  return textures_[size_t(index)]->evaluate(at)[channel];
}

}  // namespace glint
