// A photon map (Jensen 1996): photons stored where light paths land on non-specular surfaces, in a
// balanced kd-tree with radius and k-nearest queries, and the kernels of the density estimate that
// turns the photons around a point into irradiance.
#pragma once

#include "glint/math/math.h"

#include <cstdint>
#include <string>
#include <vector>

namespace glint {

struct Photon {
  glm::vec3 position{0.0f};
  glm::vec3 direction{0.0f};  // unit, from the surface back towards where the photon came from
  glm::vec3 power{0.0f};      // flux (W, in glint's colour units)
  uint8_t axis = 0;           // the kd-tree split axis of this node
};

// One photon found by a query: its index in PhotonMap::photons() and squared distance.
struct PhotonNeighbour {
  uint32_t index = 0;
  double distance2 = 0.0;
};

class PhotonMap {
 public:
  PhotonMap() = default;
  explicit PhotonMap(std::vector<Photon> photons);  // reorders them into a balanced kd-tree

  size_t size() const { return photons_.size(); }
  bool empty() const { return photons_.empty(); }
  const std::vector<Photon>& photons() const { return photons_; }
  Color total_power() const;

  // Appends every photon within `radius` of p to out (in no particular order).
  void within(const Vec3& p, double radius, std::vector<PhotonNeighbour>& out) const;
  // The k nearest photons no farther than max_radius, nearest first, into out (cleared first).
  void nearest(const Vec3& p, int k, double max_radius, std::vector<PhotonNeighbour>& out) const;

 private:
  void build(size_t lo, size_t hi);
  void within(size_t lo, size_t hi, const glm::vec3& p, double r2, std::vector<PhotonNeighbour>& out) const;
  void nearest(size_t lo, size_t hi, const glm::vec3& p, size_t k, double& r2, std::vector<PhotonNeighbour>& heap) const;

  std::vector<Photon> photons_;  // the node of range [lo, hi) is photons_[(lo + hi) / 2]
};

// Radially symmetric kernels on the unit disc, normalised so that K(|x| / r) / r^2 integrates to 1
// over the plane: K(t) for t = d / r in [0, 1], 0 beyond.
enum class PhotonKernel { Box, Cone, Epanechnikov };

PhotonKernel photon_kernel_from_name(const std::string& name);  // "box", "cone", "epanechnikov"
double photon_kernel(PhotonKernel kernel, double t);

}  // namespace glint
