// Solid noise for textures evaluated in object space: Perlin's improved noise (SIGGRAPH 2002:
// quintic fade, gradients toward the 12 edges of the cube), sums of its octaves, and POV-Ray 3.7's
// pattern-side conventions built on it (a [0, 1] noise, its Turbulence and vector DTurbulence).
// The permutation is glint's own, from a fixed seed, so values are deterministic but not POV-Ray's.
#pragma once

#include "glint/math/math.h"

namespace glint {

// In [-1, 1]; 0 at every integer lattice point.
double perlin_noise(const Vec3& p);
// Three decorrelated noises (offset copies of the same field), for displacing points.
Vec3 perlin_vector_noise(const Vec3& p);

// Octave parameters, named as POV-Ray names them.
struct Octaves {
  int octaves = 6;      // how many terms
  double omega = 0.5;   // amplitude ratio between terms
  double lambda = 2.0;  // frequency ratio between terms
};

// Fractional Brownian motion: sum of omega^i noise(lambda^i p).
double fbm(const Vec3& p, const Octaves& o);
// Perlin's turbulence (1985): sum of omega^i |noise(lambda^i p)|.
double perlin_turbulence(const Vec3& p, const Octaves& o);

// POV-Ray's N(P) in [0, 1], here (noise + 1) / 2.
double pov_noise(const Vec3& p);
// POV-Ray's scalar Turb (noise generators 2 and 3): clamp(2N(P) - 1/2, 0, 1) plus
// sum_{i>=1} omega^i (2N(lambda^i P) - 1/2).
double pov_turbulence(const Vec3& p, const Octaves& o);
// POV-Ray's DTurb: sum of omega^i DNoise(lambda^i P), DNoise a vector noise in [-1, 1]^3.
Vec3 pov_vector_turbulence(const Vec3& p, const Octaves& o);

}  // namespace glint
