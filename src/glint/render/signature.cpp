#include "glint/render/signature.h"

#include "glint/contract/integrator.h"
#include "glint/render/scene.h"

#include <algorithm>
#include <set>

namespace glint {
namespace {

// Radical inverse in base b: the Halton sequence, so probe rays are the same on every run.
double radical_inverse(uint32_t i, uint32_t base) {
  double inv = 1.0 / base, f = inv, r = 0;
  for (; i > 0; i /= base, f *= inv) r += f * (i % base);
  return r;
}
Vec3 halton3(uint32_t i) { return Vec3(radical_inverse(i, 2), radical_inverse(i, 3), radical_inverse(i, 5)); }
Vec2 halton2(uint32_t i) { return Vec2(radical_inverse(i, 7), radical_inverse(i, 11)); }

std::string quoted_name(const Shape& s, size_t index) {
  if (!s.name().empty()) return "\"" + s.name() + "\"";
  return s.plugin_name() + " #" + std::to_string(index);
}
std::string light_name(const Light& l, size_t index) {
  if (const Shape* s = l.emitting_shape()) return "emitting " + s->plugin_name() + " " + quoted_name(*s, index);
  return l.plugin_name() + " light #" + std::to_string(index);
}

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : sep) + p;
  return out;
}

// The first `count` parts, and how many more: every diffuse surface of an asset is too many to name.
std::string join_first(const std::vector<std::string>& parts, size_t count) {
  if (parts.size() <= count) return join(parts, ", ");
  return join({parts.begin(), parts.begin() + long(count)}, ", ") + " and " + std::to_string(parts.size() - count) +
         " more";
}

// A glossy lobe counts as G only where it is a surface's own image of the scene (rough mirrors and
// glass). POV-Ray's phong and specular highlights sit on a diffuse base and are evaluated at the
// lights only, so they belong to the D vertex of E S* D L.
bool sampled_glossy(unsigned lobes) { return (lobes & kLobeGlossy) && !(lobes & kLobeDiffuse); }

// Whether an ambient term stands in for the diffuse light this shape's surface receives from
// others, as in POV-Ray-style scenes: the scene has ambient light and the material an ambient
// colour (a physically based material has none). Asked at a neutral hit.
bool ambient_stands_in(const Scene& scene, const Shape& shape) {
  if (is_black(scene.ambient_light)) return false;
  if (!shape.material()) return true;  // parts with materials of their own: not asked
  Hit hit;
  hit.ng = hit.ns = Vec3(0, 0, 1);
  hit.shape = &shape;
  return !is_black(shape.material()->ambient(hit));
}

// A shape whose surface cannot light itself.
bool convex(const Shape& shape) {
  static const std::set<std::string> kConvex = {"sphere", "box", "disc", "plane", "polygon"};
  return kConvex.count(shape.plugin_name()) > 0;
}

// Lights that can emit photons: those of finite power. POV-Ray's no-falloff lights have none, and
// POV-Ray renders no caustics from them without its photon pass, so they make no L S+ D paths.
bool emits_photons(const Light& light) {
  if (light.power() > 0) return true;
  EmissionSample e;
  return light.sample_emission(Vec2(0.5), Vec2(0.5), e) && !is_black(e.power);
}

bool finite_box(const Bounds3& b) {
  return !b.empty() && glm::all(glm::lessThan(glm::abs(b.lo), Vec3(1e6))) &&
         glm::all(glm::lessThan(glm::abs(b.hi), Vec3(1e6)));
}

// The part of the scene probe rays aim at: every finite shape, the lights and the camera. An
// infinite plane is probed inside it.
Bounds3 probe_region(const Scene& scene) {
  Bounds3 region;
  for (const auto& s : scene.shapes())
    if (finite_box(s->bounds())) region.extend(s->bounds());
  region.extend(scene.camera().position());
  for (const auto& l : scene.lights())
    if (l->is_delta() || finite_box(Bounds3{l->position(), l->position()})) region.extend(l->position());
  return region;
}

Bounds3 clip(const Bounds3& b, const Bounds3& region) {
  Bounds3 c{glm::max(b.lo, region.lo), glm::min(b.hi, region.hi)};
  return c.empty() ? b : c;
}

// The lobes a shape's surfaces have: its material's, and for composites whose parts have their
// own materials, those that a few rays from the camera meet.
unsigned shape_lobes(const Scene& scene, const Shape& shape, const Bounds3& region) {
  unsigned lobes = shape.material() ? shape.material()->lobes() : kLobeNone;
  if (!shape.has_part_materials()) return lobes;
  const Bounds3 box = clip(shape.bounds(), region);
  const Vec3 eye = scene.camera().position();
  for (uint32_t i = 1; i <= 64; ++i) {
    Ray ray;
    ray.origin = eye;
    ray.direction = box.lo + halton3(i) * (box.hi - box.lo) - eye;
    Hit hit;
    if (scene.intersect(ray, hit) && hit.shape == &shape && hit.material) lobes |= hit.material->lobes();
  }
  return lobes;
}

// Where light that left a specular surface lands on a diffuse one, with the throughput of its
// chain of delta lobes.
struct Landing {
  const Shape* shape;
  Vec3 p, n;
  double weight;
};

// Follows light that left a specular surface at `hit` through delta lobes to the diffuse surfaces
// it lands on. `budget` bounds the rays of one probe (a dielectric branches in two).
void follow_specular(const Scene& scene, const Hit& hit, double throughput, int depth, int& budget,
                     std::vector<Landing>& landings) {
  if (depth > 8 || budget <= 0 || !hit.material) return;
  SpecularBranch branches[2];
  // Delta lobes are symmetric in their directions: light arriving along -wo leaves along the
  // branch direction (the refracted one for a dielectric).
  const int count = hit.material->specular_branches(hit, hit.wo, branches);
  for (int b = 0; b < count; ++b) {
    const double w = throughput * max_component(branches[b].weight);
    if (w < 0.01 || budget <= 0) continue;  // too faint to notice among the direct light
    --budget;
    Hit next;
    if (!scene.intersect(hit.spawn(branches[b].direction), next) || !next.material) continue;
    const unsigned lobes = next.material->lobes();
    if (lobes & kLobeDiffuse)
      landings.push_back({next.shape, next.p, next.ng, w});
    else if (lobes & kLobeSpecular)
      follow_specular(scene, next, w, depth + 1, budget, landings);
  }
}

// The area a set of points covers in the plane normal to n: that of the uniform ellipse with
// their covariance (4 pi sqrt(det), exact for a uniformly covered disc).
double spread_area(const std::vector<Vec3>& points, const Vec3& n) {
  if (points.size() < 2) return 0.0;
  const Vec3 t = glm::normalize(std::abs(n.x) > 0.9 ? glm::cross(n, Vec3(0, 1, 0)) : glm::cross(n, Vec3(1, 0, 0)));
  const Vec3 b = glm::cross(n, t);
  Vec3 mean(0.0);
  for (const auto& p : points) mean += p;
  mean /= double(points.size());
  double xx = 0, yy = 0, xy = 0;
  for (const auto& p : points) {
    const double x = glm::dot(p - mean, t), y = glm::dot(p - mean, b);
    xx += x * x, yy += y * y, xy += x * y;
  }
  const double k = 1.0 / double(points.size());
  return 4 * kPi * std::sqrt(std::max((xx * k) * (yy * k) - (xy * k) * (xy * k), 0.0));
}

// How much a specular shape concentrates what it catches: the largest share of the caught probes'
// throughput that lands within a disc as wide as the shape's own cross-section. That is the
// caustic's irradiance over the irradiance at the shape: near 1 for a lens or a flat mirror close
// to the floor, a few percent for a convex mirror, which spreads the light over the whole floor.
double concentration(const std::vector<Landing>& landings, const Shape* receiver, size_t caught, double caught_area) {
  const double r2 = caught_area / kPi;
  double best = 0;
  for (const auto& centre : landings) {
    if (centre.shape != receiver) continue;
    double flux = 0;
    for (const auto& l : landings)
      if (l.shape == receiver && glm::dot(l.p - centre.p, l.p - centre.p) <= r2) flux += l.weight;
    best = std::max(best, flux / double(caught));
  }
  return best;
}

// A caustic is at least this bright against the light arriving at the shape (a heuristic).
constexpr double kMinConcentration = 0.2;

void find_caustics(const Scene& scene, const Bounds3& region, const std::vector<unsigned>& lobes, int rays,
                   TransportSignature& sig) {
  const double reach = 4 * glm::length(region.hi - region.lo) + 1;
  std::vector<CausticPath> found;
  const auto& shapes = scene.shapes();
  for (size_t li = 0; li < scene.lights().size(); ++li) {
    const Light& light = *scene.lights()[li];
    if (!emits_photons(light)) continue;
    for (size_t si = 0; si < shapes.size(); ++si) {
      // Surfaces with a diffuse base (phong with some reflection) are the D of the paths.
      if (!(lobes[si] & kLobeSpecular) || (lobes[si] & kLobeDiffuse)) continue;
      const Bounds3 box = clip(shapes[si]->bounds(), region);
      std::vector<Landing> landings;
      std::vector<Vec3> caught;
      Vec3 incoming(0.0);
      for (int k = 1; k <= rays; ++k) {
        const Vec3 target = box.lo + halton3(k) * (box.hi - box.lo);
        const LightSample ls = light.sample(target, halton2(k));
        if (is_black(ls.irradiance)) continue;  // outside a spot's cone, behind an area light
        Ray ray;
        ray.origin = ls.infinite ? target + ls.wi * reach : ls.position;
        ray.direction = target - ray.origin;
        Hit hit;
        if (!scene.intersect(ray, hit) || hit.shape != shapes[si].get()) continue;
        caught.push_back(hit.p);
        incoming += glm::normalize(ray.direction);
        int budget = 16;
        follow_specular(scene, hit, 1.0, 0, budget, landings);
      }
      if (caught.size() < 2) continue;
      const double caught_area = spread_area(caught, glm::normalize(incoming));
      for (size_t ri = 0; ri < shapes.size(); ++ri)
        if (concentration(landings, shapes[ri].get(), caught.size(), caught_area) >= kMinConcentration)
          found.push_back({int(li), int(si), int(ri)});
    }
  }
  // One entry per (specular, receiver) pair, whichever lights make it.
  std::set<std::pair<int, int>> pairs;
  for (const auto& c : found) {
    if (!pairs.insert({c.specular, c.receiver}).second) continue;
    const Shape& s = *shapes[c.specular];
    const Shape& r = *shapes[c.receiver];
    const std::string material = s.material() ? s.material()->plugin_name() + " " : "";
    sig.caustics.push_back(material + s.plugin_name() + " " + quoted_name(s, c.specular) + " over diffuse " +
                           quoted_name(r, c.receiver));
    sig.caustics_short.push_back("caustics of " + quoted_name(s, c.specular) + " on " + quoted_name(r, c.receiver));
  }
  if (!found.empty()) sig.features |= kTransportCaustics;
}

std::string heckbert(const TransportSignature& sig) {
  std::vector<std::string> eye;
  if (!sig.specular.empty()) eye.push_back("S");
  if (!sig.glossy.empty()) eye.push_back("G");
  if (sig.features & kTransportInterreflection) eye.push_back("D");
  std::string paths = "E";
  if (eye.size() == 1) paths += " " + eye[0] + "*";
  if (eye.size() > 1) paths += " (" + join(eye, "|") + ")*";
  if (sig.diffuse.empty()) return paths;  // nothing diffuse: the eye sees only the background
  paths += " D";
  if (sig.features & kTransportCaustics) paths += " S+";
  return paths + " L";
}

}  // namespace

TransportSignature transport_signature(const Scene& scene, const SignatureOptions& options) {
  TransportSignature sig;
  const Bounds3 region = probe_region(scene);
  const Vec3 centre = 0.5 * (region.lo + region.hi);
  for (size_t i = 0; i < scene.lights().size(); ++i) {
    const Light& l = *scene.lights()[i];
    if (l.is_delta()) {
      sig.delta_lights.push_back(light_name(l, i));
      sig.features |= kTransportDeltaLights;
    } else if (l.sample(centre, Vec2(0.5)).infinite) {
      sig.environment_lights.push_back(light_name(l, i));
      sig.features |= kTransportEnvironment;
    } else {
      sig.area_lights.push_back(light_name(l, i));
      sig.features |= kTransportAreaLights;
    }
  }
  std::vector<unsigned> lobes;
  bool without_ambient = false, self_facing = false;
  for (size_t i = 0; i < scene.shapes().size(); ++i) {
    const Shape& s = *scene.shapes()[i];
    lobes.push_back(shape_lobes(scene, s, region));
    const std::string material = s.material() ? s.material()->plugin_name() + " " : "";
    const std::string name = material + s.plugin_name() + " " + quoted_name(s, i);
    if (lobes.back() & kLobeSpecular) sig.specular.push_back(name);
    if (sampled_glossy(lobes.back())) sig.glossy.push_back(name);
    if (lobes.back() & kLobeDiffuse) {
      sig.diffuse.push_back(name);
      without_ambient |= !ambient_stands_in(scene, s);
      self_facing |= !convex(s);
    }
    if (s.has_motion()) sig.moving.push_back(name);
  }
  if (!sig.glossy.empty()) sig.features |= kTransportGlossy;
  if (!sig.moving.empty()) sig.features |= kTransportMotion;
  sig.lens = scene.camera().has_lens();
  if (sig.lens) sig.features |= kTransportLens;
  // Diffuse interreflection is in the image where no ambient term stands in for it on some diffuse
  // surface that others (or itself) can light; or where it is asked for.
  const bool interreflects = without_ambient && (sig.diffuse.size() >= 2 || self_facing);
  if ((options.interreflection || interreflects) && !sig.diffuse.empty()) sig.features |= kTransportInterreflection;
  find_caustics(scene, region, lobes, options.caustic_rays_per_pair, sig);
  sig.paths = heckbert(sig);
  return sig;
}

std::string TransportSignature::evidence(unsigned feature) const {
  switch (feature) {
    case kTransportDeltaLights: return join(delta_lights, ", ");
    case kTransportAreaLights: return join(area_lights, ", ");
    case kTransportEnvironment: return join(environment_lights, ", ");
    case kTransportGlossy: return join(glossy, ", ");
    case kTransportMotion: return join(moving, ", ");
    case kTransportLens: return lens ? "thin-lens camera" : "";
    case kTransportCaustics: return join(caustics, "; ");
    case kTransportInterreflection:
      return (features & kTransportInterreflection) ? "between " + join_first(diffuse, 4) : "";
    default: return "";
  }
}

std::string TransportSignature::describe() const {
  static const std::pair<unsigned, const char*> kParts[] = {
      {kTransportCaustics, "caustics"},        {kTransportAreaLights, "soft shadows"},
      {kTransportGlossy, "glossy"},            {kTransportLens, "depth of field"},
      {kTransportMotion, "motion blur"},       {kTransportEnvironment, "environment"},
      {kTransportInterreflection, "interreflection"},
  };
  std::vector<std::string> parts;
  for (const auto& [bit, label] : kParts)
    if (features & bit) parts.push_back(std::string(label) + ": " + evidence(bit));
  return parts.empty() ? paths : paths + "  (" + join(parts, "; ") + ")";
}

std::string missing_paths(const TransportSignature& sig, unsigned covered) {
  const unsigned missing = sig.features & ~covered;
  std::vector<std::string> parts;
  if (missing & kTransportCaustics) parts.push_back("L S+ D paths (" + join(sig.caustics_short, ", ") + ")");
  if (missing & kTransportAreaLights) parts.push_back("soft shadows (" + sig.evidence(kTransportAreaLights) + ")");
  if (missing & kTransportGlossy) parts.push_back("E G paths (glossy " + sig.evidence(kTransportGlossy) + ")");
  if (missing & kTransportLens) parts.push_back("depth of field (" + sig.evidence(kTransportLens) + ")");
  if (missing & kTransportMotion) parts.push_back("motion blur (" + sig.evidence(kTransportMotion) + ")");
  if (missing & kTransportEnvironment)
    parts.push_back("environment light (" + sig.evidence(kTransportEnvironment) + ")");
  if (missing & kTransportInterreflection) parts.push_back("D D paths (diffuse interreflection)");
  if (missing & kTransportDeltaLights) parts.push_back("delta-light paths (" + sig.evidence(kTransportDeltaLights) + ")");
  return join(parts, " and ");
}

std::vector<const Registry::Entry*> integrators_by_cost(const Registry& registry) {
  std::vector<const Registry::Entry*> out;
  for (const Registry::Entry* e : registry.entries())
    if (e->kind == PluginKind::Integrator && e->schema.coverage.transport) out.push_back(e);
  std::stable_sort(out.begin(), out.end(), [](const Registry::Entry* a, const Registry::Entry* b) {
    return a->schema.coverage.cost < b->schema.coverage.cost;
  });
  return out;
}

const Registry::Entry* cheapest_integrator(const Registry& registry, unsigned features) {
  for (const Registry::Entry* e : integrators_by_cost(registry))
    if (!(features & ~e->schema.coverage.transport)) return e;
  return nullptr;
}

}  // namespace glint
