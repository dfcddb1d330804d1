// Caustics by light tracing (Arvo 1986, "Backward ray tracing"; Jensen 1996, the caustic photon
// map). A light pass shoots photons through specular chains and stores them where they land on
// non-specular surfaces (L S+ D); the eye pass is Whitted's, as POV-Ray 3.7 traces it (direct
// light from every light with shadow rays, recursion into each delta lobe), plus at every
// non-specular hit the density estimate of the photons around it:
//   L = sum_p f(wo, wi_p) Phi_p K(d_p / r) / r^2
// with a kernel K normalised over the unit disc. With passes > 1 the gather radius shrinks from
// pass to pass as in progressive photon mapping (Hachisuka et al. 2008) in its probabilistic form
// (Knaus and Zwicker 2011): r_{i+1}^2 = r_i^2 (i + alpha) / (i + 1), and the estimates of the
// passes are averaged, so the bias falls as passes grow while the variance stays bounded.
// Light that reaches a surface through glass arrives as photons only: shadow rays stop at any
// surface unless filtered_shadows asks for POV-Ray's straight-through filtered shadows.
#include "glint/contract/plugin.h"
#include "glint/kits/shading/photon_tracing.h"
#include "glint/kits/shading/whitted_shading.h"
#include "glint/render/render.h"
#include "glint/render/scene.h"

#include <mutex>

namespace glint {
namespace {

struct PhotonPass {
  PhotonMap map;
  double radius = 0;
  int nearest = 0;  // k for the k-nearest gather; 0 gathers everything within the radius
};

class LightTracer final : public SamplingIntegrator {
 public:
  explicit LightTracer(const Params& p)
      : limits_(p),
        photons_(uint64_t(p.get_int("photons"))),
        photon_bounces_(p.get_int("photon_bounces")),
        radius_(p.get_float("radius")),
        nearest_(p.get_int("nearest")),
        kernel_(photon_kernel_from_name(p.get_string("kernel"))),
        passes_(p.get_int("passes")),
        alpha_(p.get_float("alpha")),
        filtered_shadows_(p.get_bool("filtered_shadows")) {
    if (p.get_string("gather") == "radius") nearest_ = 0;
  }

  std::string name() const override { return "light_tracer"; }
  // The photon maps live for one render; li() reads them from every thread.
  void render(const Scene& scene, Film& film, const RenderOptions& options) const override {
    std::lock_guard<std::mutex> lock(render_mutex_);
    maps_.clear();
    double radius2 = radius_ * radius_;
    for (int i = 0; i < passes_; ++i) {
      CausticPhotonOptions o;
      o.photons = photons_;
      o.max_bounces = photon_bounces_;
      o.seed = hash_combine(film.settings().seed, uint64_t(i));
      o.cancel = options.cancel;
      PhotonPass pass;
      pass.map = trace_caustic_photons(scene, o).map;
      pass.radius = std::sqrt(radius2);
      // A k-nearest gather shrinks with the radius: k in proportion to the area.
      pass.nearest = nearest_ > 0 ? std::max(1, int(std::lround(nearest_ * radius2 / (radius_ * radius_)))) : 0;
      maps_.push_back(std::move(pass));
      radius2 *= (i + 1 + alpha_) / (i + 2);
    }
    SamplingIntegrator::render(scene, film, options);
    maps_.clear();
  }

  Color li(const Scene& scene, const Ray& ray, Sampler& sampler, AovSample* aov) const override {
    int budget = limits_.max_rays;
    return trace(scene, ray, 0, 1.0, budget, sampler, aov);
  }

 private:
  Color trace(const Scene& scene, const Ray& ray, int depth, double weight, int& budget, Sampler& sampler,
              AovSample* aov) const {
    if (!limits_.admit(depth, weight, budget)) return Color(0.0);
    Hit hit;
    if (!scene.intersect(ray, hit)) return scene.through_fog(ray, kInfinity, scene.escaped(ray));
    record_aov(hit, ray, aov);
    const Material* m = hit.material;
    if (!m) return scene.through_fog(ray, hit, Color(0.0));

    Color L = m->ambient(hit) * scene.ambient_light + m->emitted(hit);
    if (m->lobes() & (kLobeDiffuse | kLobeGlossy))
      L += pov_direct_light(scene, hit, *m, filtered_shadows_ ? ShadowRule::Filtered : ShadowRule::Opaque) +
           caustic(hit, *m);
    add_specular_continuations(L, hit, ray, *m, weight, limits_, [&](const Ray& next, double w) {
      return trace(scene, next, depth + 1, w, budget, sampler, nullptr);
    });
    return scene.through_fog(ray, hit, L);
  }

  // The photons' radiance towards wo: Material::eval includes the cosine at wi, the photons'
  // flux density is already irradiance, so the BRDF is eval / cos.
  Color caustic(const Hit& hit, const Material& m) const {
    if (maps_.empty()) return Color(0.0);
    thread_local std::vector<PhotonNeighbour> found;
    const Vec3 n = glm::dot(hit.ns, hit.wo) < 0 ? -hit.ns : hit.ns;
    Color sum(0.0);
    for (const PhotonPass& pass : maps_) {
      found.clear();
      double r = pass.radius;
      if (pass.nearest > 0) {
        pass.map.nearest(hit.p, pass.nearest, pass.radius, found);
        if (int(found.size()) == pass.nearest) r = std::sqrt(found.back().distance2);
      } else {
        pass.map.within(hit.p, pass.radius, found);
      }
      if (found.empty() || !(r > 0)) continue;
      Color pass_sum(0.0);
      for (const PhotonNeighbour& nb : found) {
        const Photon& ph = pass.map.photons()[nb.index];
        const Vec3 wi(ph.direction);
        const double cos_i = glm::dot(n, wi);
        if (cos_i <= 1e-6) continue;  // arrived on the other side of the surface
        const double k = photon_kernel(kernel_, std::sqrt(nb.distance2) / r);
        if (k == 0) continue;
        pass_sum += m.eval(hit, hit.wo, wi) / cos_i * Color(ph.power) * k;
      }
      sum += pass_sum / (r * r);
    }
    return sum / double(maps_.size());
  }

  RayTreeLimits limits_;
  uint64_t photons_;
  int photon_bounces_;
  double radius_;
  int nearest_;
  PhotonKernel kernel_;
  int passes_;
  double alpha_;
  bool filtered_shadows_;
  mutable std::mutex render_mutex_;
  mutable std::vector<PhotonPass> maps_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Integrator>(
      Schema{"integrator", "light_tracer",
             "Whitted ray tracing plus caustics (L S+ D) from a caustic photon map (Arvo's backward ray tracing).",
             with(ray_tree_params(), {
                 {"photons", ParamType::Int, 200000, "Photons emitted per pass, over all lights",
                  Range::closed(1, 1 << 30)},
                 {"photon_bounces", ParamType::Int, 16, "Specular bounces after which a photon is dropped",
                  Range::closed(1, 256)},
                 {"radius", ParamType::Float, 0.05, "Gather radius in world units (of the first pass)",
                  Range::positive()},
                 {"gather", ParamType::String, "radius", "Photons in the estimate: all within the radius, or the nearest",
                  {}, {"radius", "nearest"}},
                 {"nearest", ParamType::Int, 64, "k of a k-nearest gather (capped at the radius)",
                  Range::closed(1, 1 << 20)},
                 {"kernel", ParamType::String, "epanechnikov", "Density estimation kernel on the gather disc",
                  {}, {"epanechnikov", "cone", "box"}},
                 {"passes", ParamType::Int, 1, "Photon passes; the radius shrinks from each to the next",
                  Range::closed(1, 4096)},
                 {"alpha", ParamType::Float, 2.0 / 3.0, "Progressive radius reduction: fraction of photons kept",
                  Range::closed(0.01, 1)},
                 {"filtered_shadows", ParamType::Bool, false,
                  "Shadow rays pass through glass as in POV-Ray (light through glass then counts twice)"},
             }),
             Coverage{kTransportDeltaLights | kTransportLens | kTransportCaustics, 3, "whitted + caustic photons"}},
      [](const Params& p) { return std::make_unique<LightTracer>(p); });
}
