// POV-Ray's fractal patterns in the xy plane of object space: Mandelbrot and Julia sets of
// z^p + c and of the two magnet formulas. The value is the escape iteration over the iteration
// count outside the set and 1 inside, or one of POV-Ray's colourings of the orbit. Measured on
// POV-Ray's renders (docs/povray_model.md section 5): the Mandelbrot orbit starts at z = c and
// escapes past |z|^2 > 4; a magnet orbit starts at 0 (Mandelbrot) and ends past |z|^2 > 10^4 or
// within |z - 1|^2 < 10^-4 of the fixed point 1.
#include "glint/contract/plugin.h"
#include "glint/kits/texturing/solid_pattern.h"

#include <complex>

namespace glint {
namespace {

using Complex = std::complex<double>;

enum class Formula { Power, Magnet1, Magnet2 };

class Fractal final : public SolidPattern {
 public:
  explicit Fractal(const Params& p)
      : SolidPattern(p),
        julia_(p.get_string("set") == "julia"),
        formula_(formula_from(p.get_string("formula"))),
        exponent_(p.get_int("exponent")),
        iterations_(p.get_int("iterations")),
        interior_(p.get_int("interior")),
        exterior_(p.get_int("exterior")),
        interior_factor_(p.get_float("interior_factor")),
        exterior_factor_(p.get_float("exterior_factor")),
        warp_(get_turbulence_warp(p)) {
    if (julia_) {
      if (!p.has("c")) p.fail("set", "julia needs the constant c");
      const std::vector<double> c = p.get_floats("c");
      if (c.size() != 2) p.fail("c", "must be [real, imaginary]");
      c_ = Complex(c[0], c[1]);
    }
    if (exterior_ >= 7 && !(exterior_factor_ > 0)) p.fail("exterior_factor", "must be above 0 for exterior 7 and 8");
    if (formula_ != Formula::Power && p.has("exponent") && exponent_ != 2)
      p.fail("exponent", "applies to the power formula only");
  }

 private:
  static Formula formula_from(const std::string& name) {
    return name == "magnet1" ? Formula::Magnet1 : name == "magnet2" ? Formula::Magnet2 : Formula::Power;
  }

  Complex step(const Complex& z, const Complex& c) const {
    switch (formula_) {
      case Formula::Power: {
        Complex w = z;
        for (int i = 1; i < exponent_; ++i) w *= z;
        return w + c;
      }
      case Formula::Magnet1: {
        const Complex q = (z * z + c - 1.0) / (2.0 * z + c - 2.0);
        return q * q;
      }
      case Formula::Magnet2: {
        const Complex a = c - 1.0, b = c - 2.0;
        const Complex q = (z * z * z + 3.0 * a * z + a * b) / (3.0 * z * z + 3.0 * b * z + a * b + 1.0);
        return q * q;
      }
    }
    return z;
  }

  bool escaped(const Complex& z) const {
    if (formula_ == Formula::Power) return std::norm(z) > 4;
    return !(std::norm(z) <= 1e4) || std::norm(z - 1.0) < 1e-4;  // NaN escapes too
  }

  double value(const Vec3& point3) const override {
    const Vec3 q = warp_(point3);
    const Complex point(q.x, q.y);
    const Complex c = julia_ ? c_ : point;
    Complex z = julia_ || formula_ == Formula::Power ? point : Complex(0.0);
    double smallest = std::norm(z);
    for (int n = 0; n < iterations_; ++n) {
      z = step(z, c);
      smallest = std::min(smallest, std::norm(z));
      if (escaped(z)) return colouring(exterior_, exterior_factor_, n, z, smallest, false);
    }
    return colouring(interior_, interior_factor_, iterations_, z, smallest, true);
  }

  // POV-Ray's interior and exterior types; z is the orbit's last point.
  double colouring(int type, double factor, int n, const Complex& z, double smallest, bool inside) const {
    switch (type) {
      case 0: return factor;
      case 1: return inside ? std::sqrt(smallest) * factor : double(n) / iterations_;
      case 2: return z.real() * factor;
      case 3: return z.imag() * factor;
      case 4: return z.real() * z.real() * factor;
      case 5: return z.imag() * z.imag() * factor;
      // Inside, POV-Ray's renders give re^2 + factor im^2, not the documented |z| factor.
      case 6: return inside ? z.real() * z.real() + factor * z.imag() * z.imag() : std::abs(z) * factor;
      case 7: return std::fmod(double(n), factor) / factor;
      case 8: return std::fmod(double(n), factor + 1) / factor;
    }
    return 0;
  }

  bool julia_;
  Formula formula_;
  int exponent_, iterations_, interior_, exterior_;
  double interior_factor_, exterior_factor_;
  TurbulenceWarp warp_;
  Complex c_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  std::vector<ParamSpec> own = {
      {"set", ParamType::String, "mandel", "mandel: c is the point; julia: c is the constant c and z starts at the point",
       {}, {"mandel", "julia"}},
      {"formula", ParamType::String, "power", "power: z^exponent + c; magnet1 and magnet2: the magnetic formulas",
       {}, {"power", "magnet1", "magnet2"}},
      {"c", ParamType::Floats, Default::none(), "The Julia set's constant [real, imaginary]"},
      {"exponent", ParamType::Int, 2, "The power formula's exponent", Range::closed(2, 33)},
      {"iterations", ParamType::Int, 20, "Iterations before a point counts as inside", Range::closed(1, 1 << 20)},
      {"exterior", ParamType::Int, 1,
       "Value outside the set: 0 the factor, 1 escape iteration / iterations, 2 to 6 the last point's real, "
       "imaginary, squared real, squared imaginary part or modulus times the factor, 7 and 8 the escape iteration "
       "modulo the factor (or factor + 1) over the factor",
       Range::closed(0, 8)},
      {"exterior_factor", ParamType::Float, 1.0, "The exterior value's factor"},
      {"interior", ParamType::Int, 0,
       "Value inside the set: 0 the factor, 1 the orbit's smallest modulus times the factor, 2 to 6 as exterior",
       Range::closed(0, 6)},
      {"interior_factor", ParamType::Float, 1.0, "The interior value's factor"},
  };
  for (const ParamSpec& s : turbulence_warp_params("How far turbulence moves the point first (POV-Ray's turbulence)"))
    own.push_back(s);
  registry.add<Texture>(Schema{"texture", "fractal",
                               "POV-Ray's mandel, julia and magnet patterns: a fractal set in the xy plane.",
                               solid_pattern_params(own, "ramp", 1.0, true)},
                        [](const Params& p) { return std::make_unique<Fractal>(p); });
}
