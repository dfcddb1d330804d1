#include "glint/material.h"

#include "glint/sampling.h"

namespace glint {

// The default sampling of the non-delta lobes: cosine-weighted about the facing shading normal.
std::optional<ScatterSample> Material::sample(const Hit& hit, const Vec3& wo, const Vec2& u) const {
  if (!(lobes() & (kLobeDiffuse | kLobeGlossy))) return std::nullopt;
  Vec3 n = hit.ns;
  if (glm::dot(n, wo) < 0) n = -n;
  Vec3 t, b;
  orthonormal_basis(n, t, b);
  const Vec3 local = sample_cosine_hemisphere(u);
  ScatterSample s;
  s.wi = local.x * t + local.y * b + local.z * n;
  s.pdf = cosine_hemisphere_pdf(local.z);
  if (s.pdf <= 0) return std::nullopt;
  s.weight = eval(hit, wo, s.wi) / s.pdf;
  s.lobe = lobes() & (kLobeDiffuse | kLobeGlossy);
  return s;
}

double Material::pdf(const Hit& hit, const Vec3& wo, const Vec3& wi) const {
  Vec3 n = hit.ns;
  if (glm::dot(n, wo) < 0) n = -n;
  return cosine_hemisphere_pdf(glm::dot(n, wi));
}

}  // namespace glint
