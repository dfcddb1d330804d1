// The auto integrator: reads the scene's light-transport signature (glint/render/signature.h) and
// renders with the cheapest integrator that covers it, as each integrator declares in its schema
// (Schema::coverage: the Transport bits it renders and its relative cost). It names no integrator:
// one a plugin adds takes part as soon as it declares its coverage. The integrator is built before
// the shapes, so the choice is made in prepare(), which the builder calls once the scene is
// complete; the chosen one is created by name through the registry, never by linking its plugin.
#include "glint/contract/plugin.h"
#include "glint/render/scene.h"
#include "glint/render/signature.h"

#include <optional>
#include <stdexcept>
#include <vector>

namespace glint {
namespace {

// The parts of the scene that rule out the cheapest integrator, e.g. `glass sphere "ball" over
// diffuse "floor"`: why the choice costs more than that one.
std::string reasons(const TransportSignature& sig, const std::vector<const Registry::Entry*>& by_cost) {
  if (by_cost.empty()) return "";
  std::string out;
  for (unsigned bit = 1; bit; bit <<= 1)
    if (sig.features & bit & ~by_cost.front()->schema.coverage.transport)
      out += (out.empty() ? "" : "; ") + sig.evidence(bit);
  return out;
}

class AutoIntegrator final : public Integrator {
 public:
  explicit AutoIntegrator(const Params& p)
      : interreflection_(p.get_bool("indirect")), max_depth_(p.get_int("max_depth")), where_(p.location()) {
    if (p.has("photons")) photons_ = p.get_int("photons");
  }

  void prepare(const Scene& scene, BuildContext& context) override {
    SignatureOptions options;
    options.interreflection = interreflection_;
    const TransportSignature sig = transport_signature(scene, options);
    const auto by_cost = integrators_by_cost(context.registry());
    const std::string why = reasons(sig, by_cost);
    // The cheapest whose object covers every feature (each is asked: an object may cover less
    // than its schema says).
    for (const Registry::Entry* e : by_cost) {
      auto candidate = create(e->schema, context);
      if (sig.features & ~candidate->transport()) continue;
      chosen_ = std::move(candidate);
      method_ = e->schema.coverage.method.empty() ? e->schema.name : e->schema.coverage.method;
      break;
    }
    if (!chosen_) {
      std::string known;
      for (const auto* e : context.registry().entries())
        if (e->kind == PluginKind::Integrator) known += (known.empty() ? "" : ", ") + e->schema.name;
      throw SceneError(where_, "auto needs an integrator that covers " + sig.paths +
                                   (why.empty() ? "" : " (" + why + ")") +
                                   " and no plugin registers one (known integrators: " + known + ")");
    }
    const std::string name = chosen_->plugin_name();
    std::string line = "signature: " + sig.paths + "  ->  " + method_;
    if (!why.empty()) line += " (" + why + ")";
    if (method_ != name) line += "; integrator \"" + name + "\"";
    context.note(where_, line);
  }

  void render(const Scene& scene, Film& film, const RenderOptions& options) const override {
    if (!chosen_) throw std::logic_error("the auto integrator renders only after the builder prepared it");
    chosen_->render(scene, film, options);
  }
  std::string name() const override { return "auto"; }
  unsigned transport() const override { return chosen_ ? chosen_->transport() : 0u; }

 private:
  // The chosen method with the settings auto forwards to it, where its schema has them.
  std::shared_ptr<Integrator> create(const Schema& schema, BuildContext& context) const {
    Json settings = {{"type", schema.name}};
    if (schema.find("max_depth")) settings["max_depth"] = max_depth_;
    if (photons_ && schema.find("photons")) settings["photons"] = *photons_;
    return context.registry().create<Integrator>(Node{&settings, nullptr}, &context);
  }

  bool interreflection_;
  int max_depth_;
  std::optional<int> photons_;
  SourceLocation where_;
  std::shared_ptr<Integrator> chosen_;
  std::string method_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Integrator>(
      Schema{"integrator", "auto",
             "Picks the cheapest integrator that covers the scene's light-transport signature and says why.",
             {
                 {"indirect", ParamType::Bool, false,
                  "Diffuse interreflection (D D paths) is wanted even where an ambient term stands in for it"},
                 {"max_depth", ParamType::Int, 5, "Ray depth passed to the chosen integrator", Range::closed(1, 256)},
                 {"photons", ParamType::Int, Default::none(), "Photon count passed to the chosen integrator, where it takes one",
                  Range::closed(1, 1 << 30)},
             }},
      [](const Params& p) { return std::make_unique<AutoIntegrator>(p); });
}
