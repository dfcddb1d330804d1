// POV-Ray's area_light for the point and spot lights (docs/povray_model.md section 2): the
// parameters both declare, where the grid's points lie, and the shadow factor, which is the
// adaptive quad-tree average of the shadow over the grid.
#pragma once

#include "glint/contract/light.h"
#include "glint/contract/params.h"

#include <functional>
#include <optional>

namespace glint {

// The area_* parameters the point and spot lights declare.
std::vector<ParamSpec> shadow_grid_params();
// The grid those parameters give; none for a single point (area_size [1, 1], the default).
std::optional<ShadowGrid> shadow_grid_from(const Params& p);

// The point of the grid at (a, b), each in [-1/2, 1/2] across its axis, as seen from p: circular
// grids are stretched radially onto the ellipse, oriented ones turned to face p.
Vec3 shadow_grid_point(const ShadowGrid& grid, const Vec3& center, const Vec3& p, double a, double b);
// A point of the grid's area for u in [0, 1]^2 (the centre at u = (0.5, 0.5)), for integrators
// that sample lights: over many samples they see the grid's area, as its points become dense.
Vec3 shadow_grid_sample(const ShadowGrid& grid, const Vec3& center, const Vec3& p, const Vec2& u);

// The light that reaches p from the grid, given what a shadow ray to one point of the light lets
// through: the quad-tree average over the grid's points. A region of the grid is split while it is
// above `adaptive` levels deep or two of its neighbouring corners differ by more than 0.1 (summed
// over channels), down to single cells; its value is the mean of its four children, or of its
// four corners. seed picks the jitter, so it is the same at any thread count.
Color shadow_grid_transmittance(const ShadowGrid& grid, const Vec3& center, const Vec3& p, uint64_t seed,
                                const std::function<Color(const Vec3&)>& transmittance);

}  // namespace glint
