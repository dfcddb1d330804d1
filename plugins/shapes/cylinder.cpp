// POV-Ray's cylinder { base, cap, radius [open] }: capped unless open, solved in double precision.
#include "capped_cone.h"

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Shape>(
      Schema{"shape", "cylinder", "A cylinder between two points, capped (a closed solid) unless open.",
             {
                 {"base", ParamType::Vec3, Default::vec(0, 0, 0), "Centre of one end"},
                 {"cap", ParamType::Vec3, Default::vec(0, 1, 0), "Centre of the other end"},
                 {"radius", ParamType::Float, 1.0, "Radius", Range::positive()},
                 {"open", ParamType::Bool, false, "Leave out the end caps (then it is no solid)"},
             }},
      [](const Params& p) {
        const double r = p.get_float("radius");
        return std::make_unique<CappedCone>(p, p.get_vec3("base"), r, p.get_vec3("cap"), r, "cylinder");
      });
}
