#pragma once

#include "glint/contract/object.h"
#include "glint/contract/ray.h"

namespace glint {

// Where on the film, lens and shutter a camera ray is sampled.
struct CameraSample {
  Vec2 film;  // [0,1]^2, x to the right, y down; (0.5, 0.5) is the image centre
  Vec2 lens;  // [0,1)^2
  double time = 0.0;
};

class Camera : public Object {
 public:
  static constexpr PluginKind kKind = PluginKind::Camera;
  virtual Ray generate_ray(const CameraSample& sample) const = 0;
  virtual bool has_lens() const { return false; }  // depth of field: lens samples matter
  virtual Vec3 position() const = 0;
  // Whether the camera forms an image at this film position; where it does not (outside a
  // fisheye's circle) the film is black and no ray is traced.
  virtual bool sees(const Vec2& film) const { (void)film; return true; }
  // The width in world units that one pixel covers at p (0 where the camera cannot say):
  // shapes that tessellate aim for edges about this long.
  virtual double pixel_footprint(const Vec3& p) const { (void)p; return 0.0; }
};

}  // namespace glint
