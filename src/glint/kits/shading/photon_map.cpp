#include "glint/kits/shading/photon_map.h"

#include <algorithm>
#include <stdexcept>

namespace glint {

PhotonMap::PhotonMap(std::vector<Photon> photons) : photons_(std::move(photons)) {
  if (photons_.size() > UINT32_MAX) throw std::length_error("photon map: more than 2^32 photons");
  build(0, photons_.size());
}

// Median split on the axis of largest extent: a balanced tree stored in place, so a query
// descends by index arithmetic alone (Jensen, "Realistic Image Synthesis Using Photon Mapping",
// section 6.3, without the heap layout).
void PhotonMap::build(size_t lo, size_t hi) {
  if (hi - lo < 2) return;
  glm::vec3 a(kInfinity), b(-kInfinity);
  for (size_t i = lo; i < hi; ++i) {
    a = glm::min(a, photons_[i].position);
    b = glm::max(b, photons_[i].position);
  }
  const glm::vec3 extent = b - a;
  const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
  const size_t mid = (lo + hi) / 2;
  std::nth_element(photons_.begin() + lo, photons_.begin() + mid, photons_.begin() + hi,
                   [axis](const Photon& p, const Photon& q) { return p.position[axis] < q.position[axis]; });
  photons_[mid].axis = uint8_t(axis);
  build(lo, mid);
  build(mid + 1, hi);
}

Color PhotonMap::total_power() const {
  Color sum(0.0);
  for (const Photon& p : photons_) sum += Color(p.power);
  return sum;
}

void PhotonMap::within(const Vec3& p, double radius, std::vector<PhotonNeighbour>& out) const {
  if (photons_.empty() || !(radius > 0)) return;
  within(0, photons_.size(), glm::vec3(p), radius * radius, out);
}

void PhotonMap::within(size_t lo, size_t hi, const glm::vec3& p, double r2, std::vector<PhotonNeighbour>& out) const {
  while (lo < hi) {
    const size_t mid = (lo + hi) / 2;
    const Photon& node = photons_[mid];
    const glm::vec3 d = node.position - p;
    const double d2 = double(d.x) * d.x + double(d.y) * d.y + double(d.z) * d.z;
    if (d2 <= r2) out.push_back({uint32_t(mid), d2});
    const double along = p[node.axis] - node.position[node.axis];
    // Descend into the near side by looping; visit the far side only if the ball crosses the plane.
    if (along < 0) {
      if (along * along <= r2) within(mid + 1, hi, p, r2, out);
      hi = mid;
    } else {
      if (along * along <= r2) within(lo, mid, p, r2, out);
      lo = mid + 1;
    }
  }
}

namespace {
bool farther(const PhotonNeighbour& a, const PhotonNeighbour& b) { return a.distance2 < b.distance2; }
}  // namespace

void PhotonMap::nearest(const Vec3& p, int k, double max_radius, std::vector<PhotonNeighbour>& out) const {
  out.clear();
  if (photons_.empty() || k <= 0 || !(max_radius > 0)) return;
  double r2 = max_radius * max_radius;
  nearest(0, photons_.size(), glm::vec3(p), size_t(k), r2, out);
  std::sort_heap(out.begin(), out.end(), farther);
}

// A max-heap of the best k so far; once full, its largest distance bounds the search.
void PhotonMap::nearest(size_t lo, size_t hi, const glm::vec3& p, size_t k, double& r2,
                        std::vector<PhotonNeighbour>& heap) const {
  if (lo >= hi) return;
  const size_t mid = (lo + hi) / 2;
  const Photon& node = photons_[mid];
  const double along = p[node.axis] - node.position[node.axis];
  const bool left_first = along < 0;
  nearest(left_first ? lo : mid + 1, left_first ? mid : hi, p, k, r2, heap);
  const glm::vec3 d = node.position - p;
  const double d2 = double(d.x) * d.x + double(d.y) * d.y + double(d.z) * d.z;
  if (d2 <= r2) {
    if (heap.size() == k) {
      std::pop_heap(heap.begin(), heap.end(), farther);
      heap.pop_back();
    }
    heap.push_back({uint32_t(mid), d2});
    std::push_heap(heap.begin(), heap.end(), farther);
    if (heap.size() == k) r2 = heap.front().distance2;
  }
  if (along * along <= r2) nearest(left_first ? mid + 1 : lo, left_first ? hi : mid, p, k, r2, heap);
}

PhotonKernel photon_kernel_from_name(const std::string& name) {
  if (name == "box") return PhotonKernel::Box;
  if (name == "cone") return PhotonKernel::Cone;
  if (name == "epanechnikov") return PhotonKernel::Epanechnikov;
  throw std::invalid_argument("unknown photon kernel \"" + name + "\"");
}

double photon_kernel(PhotonKernel kernel, double t) {
  if (!(t >= 0) || t > 1) return 0.0;
  switch (kernel) {
    case PhotonKernel::Box: return 1.0 / kPi;                        // 1 / (pi r^2) over the disc
    case PhotonKernel::Cone: return 3.0 / kPi * (1.0 - t);            // Jensen's cone filter, k = 1
    case PhotonKernel::Epanechnikov: return 2.0 / kPi * (1.0 - t * t);
  }
  return 0.0;
}

}  // namespace glint
