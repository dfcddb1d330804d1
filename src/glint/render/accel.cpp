#include "glint/render/accel.h"

#include "glint/contract/shape.h"
#include "glint/render/ray_counts.h"

#include <embree3/rtcore.h>
#include <pmmintrin.h>
#include <xmmintrin.h>

#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <string>

namespace glint {
namespace {

void on_embree_error(void*, RTCError code, const char* message) {
  if (code != RTC_ERROR_NONE) std::fprintf(stderr, "glint: embree error %d: %s\n", int(code), message);
}

RTCDevice shared_device() {
  static RTCDevice device = [] {
    RTCDevice d = rtcNewDevice("");
    if (!d) throw std::runtime_error("cannot create the Embree device");
    rtcSetDeviceErrorFunction(d, on_embree_error, nullptr);
    return d;
  }();
  return device;
}

// The intersection context: Embree's, followed by the double-precision ray and the best
// analytic hit so far (Embree only keeps float). Inside an instance, analytic shapes get the
// double ray in the prototype's frame.
struct Context {
  using Placements = std::vector<const Transform*>;
  Context(const Ray& r, const Placements& p) : ray(&r), placements(&p) { rtcInitIntersectContext(&embree); }
  RTCIntersectContext embree;
  const Ray* ray;
  const Placements* placements;  // the instance transforms, by geometry id
  double best_t = kInfinity;
  unsigned best_instance = RTC_INVALID_GEOMETRY_ID;
  unsigned best_geometry = RTC_INVALID_GEOMETRY_ID;
  unsigned best_primitive = 0;
  Vec2 best_uv{0.0};

  // The double ray in the frame of the instance Embree is traversing (t is the same in both).
  Ray local_ray(unsigned instance) const {
    if (instance == RTC_INVALID_GEOMETRY_ID) return *ray;
    const Transform& m = *(*placements)[instance];
    Ray local = *ray;
    local.origin = m.inverse_point(ray->origin);
    local.direction = m.inverse_vector(ray->direction);
    return local;
  }
};

// Embree ray masks: a shape is seen by the kinds of ray it has a bit for; shadow rays see the
// shapes that cast shadows.
constexpr unsigned kSeenByCamera = 1, kBlocksLight = 2, kSeenInReflections = 4, kSeenByOtherRays = 8;

unsigned geometry_mask(const Shape* owner) {
  if (!owner) return kSeenByCamera | kBlocksLight | kSeenInReflections | kSeenByOtherRays;
  return kSeenByOtherRays | (owner->casts_shadows() ? kBlocksLight : 0) | (owner->seen_by_camera() ? kSeenByCamera : 0) |
         (owner->seen_in_reflections() ? kSeenInReflections : 0);
}

unsigned ray_mask(const Ray& ray, bool shadow) {
  if (shadow) return kBlocksLight;
  switch (ray.kind) {
    case RayKind::Camera: return kSeenByCamera;
    case RayKind::Reflected: return kSeenInReflections;
    case RayKind::Other: return kSeenByOtherRays;
  }
  return kSeenByOtherRays;
}

RTCRay to_embree(const Ray& r, unsigned mask) {
  RTCRay e{};
  e.org_x = float(r.origin.x);
  e.org_y = float(r.origin.y);
  e.org_z = float(r.origin.z);
  e.dir_x = float(r.direction.x);
  e.dir_y = float(r.direction.y);
  e.dir_z = float(r.direction.z);
  e.tnear = float(r.tmin);
  e.tfar = r.tmax >= double(std::numeric_limits<float>::max()) ? std::numeric_limits<float>::infinity()
                                                               : float(r.tmax);
  e.time = float(r.time);
  e.mask = mask;
  e.flags = 0;
  return e;
}

void user_bounds(const RTCBoundsFunctionArguments* args) {
  const auto* g = static_cast<const UserGeometry*>(args->geometryUserPtr);
  Bounds3 b = g->primitive_bounds_at(args->primID, args->timeStep);
  // Pad by more than float rounding: Embree traverses with the float-rounded ray.
  const Vec3 pad = 1e-5 * (glm::abs(b.lo) + glm::abs(b.hi) + (b.hi - b.lo)) + Vec3(1e-30);
  b.lo -= pad;
  b.hi += pad;
  RTCBounds* out = args->bounds_o;
  out->lower_x = std::nextafter(float(b.lo.x), -INFINITY);
  out->lower_y = std::nextafter(float(b.lo.y), -INFINITY);
  out->lower_z = std::nextafter(float(b.lo.z), -INFINITY);
  out->upper_x = std::nextafter(float(b.hi.x), INFINITY);
  out->upper_y = std::nextafter(float(b.hi.y), INFINITY);
  out->upper_z = std::nextafter(float(b.hi.z), INFINITY);
}

void user_intersect(const RTCIntersectFunctionNArguments* args) {
  if (!args->valid[0]) return;
  auto* ctx = reinterpret_cast<Context*>(args->context);
  const auto* g = static_cast<const UserGeometry*>(args->geometryUserPtr);
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
  const float tfar = RTCRayN_tfar(ray, args->N, 0);
  const unsigned instance = args->context->instID[0];
  const bool best_is_ours = ctx->best_geometry != RTC_INVALID_GEOMETRY_ID &&
                            RTCHitN_geomID(hit, args->N, 0) == ctx->best_geometry &&
                            RTCHitN_instID(hit, args->N, 0, 0) == ctx->best_instance;
  const double tmax = best_is_ours ? ctx->best_t : std::min(double(tfar), ctx->ray->tmax);
  double t;
  Vec2 uv;
  if (!g->intersect(ctx->local_ray(instance), args->primID, tmax, t, uv)) return;
  RTCRayN_tfar(ray, args->N, 0) = float(t);
  RTCHitN_Ng_x(hit, args->N, 0) = 0.f;
  RTCHitN_Ng_y(hit, args->N, 0) = 0.f;
  RTCHitN_Ng_z(hit, args->N, 0) = 1.f;
  RTCHitN_u(hit, args->N, 0) = float(uv.x);
  RTCHitN_v(hit, args->N, 0) = float(uv.y);
  RTCHitN_primID(hit, args->N, 0) = args->primID;
  RTCHitN_geomID(hit, args->N, 0) = args->geomID;
  RTCHitN_instID(hit, args->N, 0, 0) = instance;
  ctx->best_t = t;
  ctx->best_instance = instance;
  ctx->best_geometry = args->geomID;
  ctx->best_primitive = args->primID;
  ctx->best_uv = uv;
}

void user_occluded(const RTCOccludedFunctionNArguments* args) {
  if (!args->valid[0]) return;
  auto* ctx = reinterpret_cast<Context*>(args->context);
  const auto* g = static_cast<const UserGeometry*>(args->geometryUserPtr);
  const double tmax = std::min(double(RTCRayN_tfar(args->ray, args->N, 0)), ctx->ray->tmax);
  double t;
  Vec2 uv;
  if (g->intersect(ctx->local_ray(args->context->instID[0]), args->primID, tmax, t, uv))
    RTCRayN_tfar(args->ray, args->N, 0) = -std::numeric_limits<float>::infinity();
}

// Shares the triangles' index buffer with Embree (three indices a triangle).
void set_index_buffer(RTCGeometry geom, const std::vector<uint32_t>& indices) {
  rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, indices.data(), 0,
                             3 * sizeof(uint32_t), indices.size() / 3);
}

// The last step of every add_*: commit, attach, and remember which shape owns the geometry.
unsigned attach(RTCScene scene, RTCGeometry geom, std::vector<const Shape*>& owners, const Shape* owner) {
  rtcSetGeometryMask(geom, geometry_mask(owner));
  rtcCommitGeometry(geom);
  const unsigned id = rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
  if (owners.size() <= id) owners.resize(id + 1, nullptr);
  owners[id] = owner;
  return id;
}

}  // namespace

struct Accel::Impl {
  RTCScene scene = nullptr;
  Context::Placements transforms;  // by geometry id; set for instances only
  std::vector<unsigned> placements;   // which placement of its owner an instance is
};

Accel::Accel() : impl_(std::make_unique<Impl>()) {
  impl_->scene = rtcNewScene(shared_device());
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
}

Accel::~Accel() {
  if (impl_->scene) rtcReleaseScene(impl_->scene);
}

unsigned Accel::add_triangles(const std::vector<float>& positions, size_t vertex_count,
                              const std::vector<uint32_t>& indices, const Shape* owner) {
  if (positions.size() < 3 * vertex_count + 1)
    throw std::logic_error("add_triangles: the position buffer needs one float of padding");
  RTCGeometry geom = rtcNewGeometry(shared_device(), RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, positions.data(), 0,
                             3 * sizeof(float), vertex_count);
  set_index_buffer(geom, indices);
  return attach(impl_->scene, geom, owners_, owner);
}

unsigned Accel::add_moving_triangles(const std::vector<std::vector<float>>& positions, size_t vertex_count,
                                     const std::vector<uint32_t>& indices, const Shape* owner) {
  if (positions.size() < 2) throw std::logic_error("add_moving_triangles: a moving mesh needs two time steps or more");
  for (const auto& p : positions)
    if (p.size() < 3 * vertex_count + 1)
      throw std::logic_error("add_moving_triangles: each position buffer needs one float of padding");
  RTCGeometry geom = rtcNewGeometry(shared_device(), RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetGeometryTimeStepCount(geom, unsigned(positions.size()));
  for (unsigned step = 0; step < positions.size(); ++step)
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, step, RTC_FORMAT_FLOAT3, positions[step].data(), 0,
                               3 * sizeof(float), vertex_count);
  set_index_buffer(geom, indices);
  return attach(impl_->scene, geom, owners_, owner);
}

unsigned Accel::add_user_geometry(const UserGeometry* geometry, const Shape* owner) {
  RTCGeometry geom = rtcNewGeometry(shared_device(), RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(geom, unsigned(geometry->primitive_count()));
  if (geometry->time_steps() > 1) rtcSetGeometryTimeStepCount(geom, geometry->time_steps());
  rtcSetGeometryUserData(geom, const_cast<UserGeometry*>(geometry));
  rtcSetGeometryBoundsFunction(geom, user_bounds, nullptr);
  rtcSetGeometryIntersectFunction(geom, user_intersect);
  rtcSetGeometryOccludedFunction(geom, user_occluded);
  return attach(impl_->scene, geom, owners_, owner);
}

unsigned Accel::add_instance(const Accel& prototype, const Transform& to_world, const Shape* owner,
                             unsigned placement) {
  RTCGeometry geom = rtcNewGeometry(shared_device(), RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(geom, prototype.impl_->scene);
  float m[12];  // 3x4, column-major
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 3; ++r) m[3 * c + r] = float(to_world.matrix()[c][r]);
  rtcSetGeometryTransform(geom, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, m);
  const unsigned id = attach(impl_->scene, geom, owners_, owner);
  impl_->transforms.resize(owners_.size(), nullptr);
  impl_->transforms[id] = &to_world;
  impl_->placements.resize(owners_.size(), kNoGeometry);
  impl_->placements[id] = placement;
  return id;
}

void Accel::commit() { rtcCommitScene(impl_->scene); }

// Embree asserts that a ray's origin and direction lie within ±1.844e18 (its FLT_LARGE) and
// that tnear is not negative; a ray that does not fit hits nothing (the builder refuses scenes
// that reach that far, so only a degenerate secondary ray gets here).
bool traceable(const RTCRay& r) {
  constexpr float kLarge = 1.8e18f;
  const auto fits = [&](float v) { return std::abs(v) <= kLarge; };  // false for NaN
  return fits(r.org_x) && fits(r.org_y) && fits(r.org_z) && fits(r.dir_x) && fits(r.dir_y) && fits(r.dir_z) &&
         r.tnear >= 0 && !(r.tnear > r.tfar) && (r.dir_x != 0 || r.dir_y != 0 || r.dir_z != 0);
}

bool Accel::intersect(const Ray& ray, RawHit& out, bool shadow) const {
  Context ctx(ray, impl_->transforms);
  RTCRayHit rh;
  rh.ray = to_embree(ray, ray_mask(ray, shadow));
  if (!traceable(rh.ray)) return false;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  shadow ? count_shadow_ray() : count_closest_ray();
  rtcIntersect1(impl_->scene, &ctx.embree, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  out.geometry = rh.hit.geomID;
  out.primitive = rh.hit.primID;
  if (const unsigned inst = rh.hit.instID[0]; inst != RTC_INVALID_GEOMETRY_ID) {
    out.shape = owners_[inst];
    out.instance = impl_->placements[inst];
  } else {
    out.shape = owners_[rh.hit.geomID];
    out.instance = kNoGeometry;
  }
  if (rh.hit.geomID == ctx.best_geometry && rh.hit.primID == ctx.best_primitive &&
      rh.hit.instID[0] == ctx.best_instance) {
    out.t = ctx.best_t;
    out.uv = ctx.best_uv;
  } else {
    out.t = rh.ray.tfar;
    out.uv = Vec2(rh.hit.u, rh.hit.v);
  }
  return true;
}

bool Accel::occluded(const Ray& ray) const {
  Context ctx(ray, impl_->transforms);
  RTCRay r = to_embree(ray, kBlocksLight);
  if (!traceable(r)) return false;
  count_shadow_ray();
  rtcOccluded1(impl_->scene, &ctx.embree, &r);
  return r.tfar == -std::numeric_limits<float>::infinity();
}

std::string embree_description() {
  const auto version = rtcGetDeviceProperty(shared_device(), RTC_DEVICE_PROPERTY_VERSION);
  return "Embree " + std::to_string(version / 10000) + "." + std::to_string(version / 100 % 100) + "." +
         std::to_string(version % 100);
}

void enable_fast_float_mode() {
  _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
  _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

}  // namespace glint
