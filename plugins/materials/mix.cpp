// A blend of two materials by a scalar texture w: (1 - w) a + w b, term by term (POV-Ray's
// texture patterns: a checker of textures is a mix by the checker's 0 or 1, a texture_map one by
// the pattern's value). Both parts see the mix's shading normal; their delta branches add where
// they go the same way.
#include "glint/contract/plugin.h"

namespace glint {
namespace {

class Mix final : public Material {
 public:
  explicit Mix(const Params& p) : a_(p.get_material("a")), b_(p.get_material("b")), amount_(p.get_texture("amount")) {}

  unsigned lobes() const override { return a_->lobes() | b_->lobes(); }

  Color eval(const Hit& hit, const Vec3& wo, const Vec3& wi, unsigned lobes) const override {
    const double w = weight(hit);
    Color c(0.0);
    if (w < 1) c += (1 - w) * a_->eval(hit, wo, wi, lobes);
    if (w > 0) c += w * b_->eval(hit, wo, wi, lobes);
    return c;
  }

  std::optional<ScatterSample> sample(const Hit& hit, const Vec3& wo, const Vec2& u) const override {
    // One part by its weight, the other's share added through the mixture's pdf.
    const double w = weight(hit);
    const bool pick_b = u.x < w;
    const Vec2 v(pick_b ? u.x / w : (u.x - w) / (1 - w), u.y);
    auto s = (pick_b ? b_ : a_)->sample(hit, wo, v);
    if (!s || w == 0 || w == 1) return s;
    const double p = pdf(hit, wo, s->wi);
    if (!(p > 0)) return std::nullopt;
    s->weight = eval(hit, wo, s->wi, kLobeAll) / p;
    s->pdf = p;
    return s;
  }

  double pdf(const Hit& hit, const Vec3& wo, const Vec3& wi) const override {
    const double w = weight(hit);
    return (w < 1 ? (1 - w) * a_->pdf(hit, wo, wi) : 0.0) + (w > 0 ? w * b_->pdf(hit, wo, wi) : 0.0);
  }

  int specular_branches(const Hit& hit, const Vec3& wo, SpecularBranch* out) const override {
    const double w = weight(hit);
    int n = 0;
    auto add = [&](const Material& m, double share) {
      if (share <= 0) return;
      SpecularBranch parts[2];
      for (int i = 0, k = m.specular_branches(hit, wo, parts); i < k; ++i) {
        parts[i].weight *= share;
        int j = 0;
        while (j < n && !(out[j].lobe == parts[i].lobe && glm::length(out[j].direction - parts[i].direction) < 1e-12))
          ++j;
        if (j < n) {
          out[j].weight += parts[i].weight;
        } else if (n < 2) {
          out[n++] = parts[i];
        } else {
          // Three ways at once (two refractions of different index, blended): the lesser is lost.
          int weakest = max_component(out[0].weight) < max_component(out[1].weight) ? 0 : 1;
          if (max_component(parts[i].weight) > max_component(out[weakest].weight)) out[weakest] = parts[i];
        }
      }
    };
    add(*a_, 1 - w);
    add(*b_, w);
    return n;
  }

  Color ambient(const Hit& hit) const override {
    const double w = weight(hit);
    return (w < 1 ? (1 - w) * a_->ambient(hit) : Color(0.0)) + (w > 0 ? w * b_->ambient(hit) : Color(0.0));
  }
  Color shadow_filter(const Hit& hit) const override {
    const double w = weight(hit);
    return (1 - w) * a_->shadow_filter(hit) + w * b_->shadow_filter(hit);
  }
  Color albedo(const Hit& hit) const override {
    const double w = weight(hit);
    return (1 - w) * a_->albedo(hit) + w * b_->albedo(hit);
  }

 private:
  double weight(const Hit& hit) const { return std::clamp(amount_->evaluate(hit).x, 0.0, 1.0); }

  std::shared_ptr<const Material> a_, b_;
  std::shared_ptr<const Texture> amount_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Material>(
      Schema{"material", "mix",
             "Two materials blended by a scalar texture, (1 - amount) a + amount b (POV-Ray's texture patterns).",
             {
                 {"a", ParamType::Material, Default::none(), "The material where amount is 0"},
                 {"b", ParamType::Material, Default::none(), "The material where amount is 1"},
                 {"amount", ParamType::Texture, 0.5, "How much of b, clamped to [0, 1] (channel 0)"},
             }},
      [](const Params& p) { return std::make_unique<Mix>(p); });
}
