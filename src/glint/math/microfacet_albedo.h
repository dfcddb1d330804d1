// Directional albedo of the single-scattering GGX reflection lobe with Schlick's Fresnel,
// F = F0 (1 - s) + F90 s with s = (1 - wo.m)^5, tabulated over (cos theta_o, roughness):
//   E_ss(mu) = F0 A(mu) + F90 B(mu),  E(mu) = A(mu) + B(mu) the albedo with F = 1.
// Materials use it to put back what single scattering loses (Kulla and Conty 2017, "Revisiting
// physically based shading at Imageworks": a lobe (1 - E(mu_o)) (1 - E(mu_i)) / (pi (1 - E_avg))
// that is reciprocal and makes a white lobe reflect everything) and to couple a diffuse base under
// a dielectric coating with the energy the coating leaves (docs/principled.md).
//
// The table is bilinear in mu and roughness; its cosine-weighted averages are those of the same
// piecewise-linear function, integrated exactly, so a lobe normalised by them conserves energy to
// the precision of the interpolation, not of a second quadrature.
#pragma once

#include <mutex>

namespace glint {

struct SchlickAlbedo {
  double a = 0;  // the part weighted by F0
  double b = 0;  // the part weighted by F90
  double total() const { return a + b; }
};

class GgxAlbedoTable {
 public:
  static constexpr int kMuSteps = 32;
  static constexpr int kRoughnessSteps = 32;

  // The one table, shared by every material. Each roughness row is computed when first read
  // (about 3 ms; all 32 take 0.1 s), safely from any thread.
  static const GgxAlbedoTable& get();
  // A table computed by quadrature with samples^2 visible normals per entry (tests compare sizes).
  explicit GgxAlbedoTable(int samples);

  // Albedo from direction cosine mu (0..1) for roughness r (alpha = r^2).
  SchlickAlbedo at(double mu, double roughness) const;
  // Its average over the hemisphere, 2 * integral of albedo(mu) mu dmu.
  SchlickAlbedo average(double roughness) const;

 private:
  struct Entry {
    double a, b;
  };
  void fill_row(int r) const;

  int samples_;
  mutable std::once_flag row_once_[kRoughnessSteps];
  mutable Entry entries_[kRoughnessSteps][kMuSteps];
  mutable Entry averages_[kRoughnessSteps];
};

}  // namespace glint
