// The weighted mean of several textures (POV-Ray's average pattern over a pigment_map: each
// entry's weight times its colour, over the sum of the weights).
#include "glint/contract/plugin.h"

namespace glint {
namespace {

class Average final : public Texture {
 public:
  explicit Average(const Params& p) : textures_(p.get_textures("textures")) {
    std::vector<double> weights = p.has("weights") ? p.get_floats("weights") : std::vector<double>(textures_.size(), 1.0);
    if (weights.size() != textures_.size())
      p.fail("weights", "needs one weight for each of the " + std::to_string(textures_.size()) + " textures, not " +
                            std::to_string(weights.size()));
    double total = 0;
    for (const double w : weights) total += w;
    if (!(total > 0)) p.fail("weights", "must not sum to 0");
    for (const double w : weights) weights_.push_back(w / total);
  }

  Color evaluate(const Hit& hit) const override {
    Color sum(0.0);
    for (size_t i = 0; i < textures_.size(); ++i)
      if (weights_[i] != 0) sum += weights_[i] * textures_[i]->evaluate(hit);
    return sum;
  }

 private:
  std::vector<std::shared_ptr<const Texture>> textures_;
  std::vector<double> weights_;  // normalised to sum to 1
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Texture>(
      Schema{"texture", "average", "The weighted mean of several textures (POV-Ray's average pattern).",
             {
                 {"textures", ParamType::Textures, Default::required(), "The colours or textures to average",
                  Range::non_negative()},
                 {"weights", ParamType::Floats, Default::none(),
                  "Each texture's relative weight (default 1 each); the mean divides by their sum", Range::non_negative()},
             }},
      [](const Params& p) { return std::make_unique<Average>(p); });
}
