// The auto integrator: reads the scene's light-transport signature (src/glint/signature.h) and
// renders with the cheapest method that covers it: whitted for E S* D L with delta lights,
// distributed where area lights, glossy lobes, a lens or motion appear, light_tracer where L S+ D
// paths exist, path for diffuse interreflection. The integrator is built before the shapes, so
// the choice is made in prepare(), which the builder calls once the scene is complete. The
// chosen method is created by name through the registry, never by linking its plugin.
#include "glint/builder.h"
#include "glint/plugin.h"
#include "glint/scene.h"
#include "glint/signature.h"

#include <algorithm>
#include <iterator>
#include <optional>
#include <stdexcept>

namespace glint {
namespace {

// From cheapest to most general: a choice that turns out not to cover the scene moves on.
const char* const kByCost[] = {"whitted", "distributed", "light_tracer", "path"};

// The parts of the scene that decided the choice, e.g. `glass sphere "ball" over diffuse "floor"`.
std::string reasons(const TransportSignature& sig, const std::string& choice) {
  std::vector<unsigned> bits;
  if (choice == "path") bits = {kTransportInterreflection, kTransportEnvironment};
  if (choice == "light_tracer") bits = {kTransportCaustics};
  if (choice == "distributed")
    bits = {kTransportAreaLights, kTransportGlossy, kTransportLens, kTransportMotion};
  std::string out;
  for (unsigned bit : bits)
    if (sig.features & bit) out += (out.empty() ? "" : "; ") + sig.evidence(bit);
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
    const std::string wanted = cheapest_integrator(sig.features);
    const std::string why = reasons(sig, wanted);
    if (!context.registry().find(PluginKind::Integrator, wanted)) {
      std::string known;
      for (const auto* e : context.registry().entries())
        if (e->kind == PluginKind::Integrator) known += (known.empty() ? "" : ", ") + e->schema.name;
      throw SceneError(where_, "auto needs the \"" + wanted + "\" integrator for " + sig.paths +
                                   (why.empty() ? "" : " (" + why + ")") +
                                   " and no plugin registers it (known integrators: " + known + ")");
    }
    chosen_ = create(wanted, context);
    // A method that declares less than the scene has gives way to a later one that covers it all.
    const auto* next = std::find(std::begin(kByCost), std::end(kByCost), wanted);
    for (++next; next != std::end(kByCost) && (sig.features & ~chosen_->transport()); ++next) {
      if (!context.registry().find(PluginKind::Integrator, *next)) continue;
      auto candidate = create(*next, context);
      if (!(sig.features & ~candidate->transport())) chosen_ = std::move(candidate);
    }
    const std::string name = chosen_->plugin_name();
    std::string line = "signature: " + sig.paths + "  ->  ";
    line += name == wanted ? describe_method(sig.features) : name + " (" + wanted + " does not cover it)";
    if (!why.empty()) line += " (" + why + ")";
    if (name == wanted && name != describe_method(sig.features)) line += "; integrator \"" + name + "\"";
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
  std::shared_ptr<Integrator> create(const std::string& name, BuildContext& context) const {
    const Schema& schema = context.registry().find(PluginKind::Integrator, name)->schema;
    Json settings = {{"type", name}};
    if (schema.find("max_depth")) settings["max_depth"] = max_depth_;
    if (photons_ && schema.find("photons")) settings["photons"] = *photons_;
    return context.registry().create<Integrator>(Node{&settings, nullptr}, &context);
  }

  bool interreflection_;
  int max_depth_;
  std::optional<int> photons_;
  SourceLocation where_;
  std::shared_ptr<Integrator> chosen_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Integrator>(
      Schema{"integrator", "auto",
             "Picks the cheapest integrator that covers the scene's light-transport signature and says why.",
             {
                 {"indirect", ParamType::Bool, false, "Diffuse interreflection (D D paths) is wanted: path tracing"},
                 {"max_depth", ParamType::Int, 5, "Ray depth passed to the chosen integrator", Range::closed(1, 256)},
                 {"photons", ParamType::Int, Default::none(), "Photon count passed to light_tracer",
                  Range::closed(1, 1 << 30)},
             }},
      [](const Params& p) { return std::make_unique<AutoIntegrator>(p); });
}
