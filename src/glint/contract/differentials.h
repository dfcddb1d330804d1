// Ray differentials carried through perfect specular reflection and refraction (Igehy 1999,
// "Tracing Ray Differentials", section 3): the spawned ray gets the neighbouring pixels' rays to
// first order, from the footprint on the surface (Hit::dpdx, dpdy) and the way the normal turns
// across it (Hit::dndu, dndv with the uv derivatives).
#pragma once

#include "glint/contract/ray.h"

namespace glint {

// The derivative of v / |v| when v changes by dv (zero for v = 0).
Vec3 unit_vector_derivative(const Vec3& v, const Vec3& dv);

// A ray leaving `hit` in the mirror direction `direction` (the reflection of `incoming` about the
// facing shading normal). `hit` must be the hit of `incoming`, its differentials filled from it
// (Scene::intersect does). Without differentials on `incoming` this is hit.spawn(direction).
Ray spawn_reflected(const Hit& hit, const Ray& incoming, const Vec3& direction);

// The same for the refracted direction, with eta = n_incident / n_transmitted.
Ray spawn_refracted(const Hit& hit, const Ray& incoming, const Vec3& direction, double eta);

}  // namespace glint
