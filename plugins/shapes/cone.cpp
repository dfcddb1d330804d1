// POV-Ray's cone { base, base_radius, cap, cap_radius [open] }: a frustum, capped unless open.
#include "capped_cone.h"

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Shape>(
      Schema{"shape", "cone", "A cone or frustum between two points, capped (a closed solid) unless open.",
             {
                 {"base", ParamType::Vec3, Default::vec(0, 0, 0), "Centre of the base"},
                 {"base_radius", ParamType::Float, 1.0, "Radius at the base", Range::non_negative()},
                 {"cap", ParamType::Vec3, Default::vec(0, 1, 0), "Centre of the other end"},
                 {"cap_radius", ParamType::Float, 0.0, "Radius at the other end", Range::non_negative()},
                 {"open", ParamType::Bool, false, "Leave out the end caps (then it is no solid)"},
             }},
      [](const Params& p) {
        const double r0 = p.get_float("base_radius"), r1 = p.get_float("cap_radius");
        if (r0 == 0 && r1 == 0) p.fail("cap_radius", "and base_radius are both 0: the cone has no volume");
        return std::make_unique<CappedCone>(p, p.get_vec3("base"), r0, p.get_vec3("cap"), r1, "cone");
      });
}
