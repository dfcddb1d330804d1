// The resolved scene: what the builder would build, as data. Every plugin node with every
// parameter written out (defaults filled in, validated by the plugins' schemas), transforms as
// matrices, paths absolute, includes merged, the film read as the builder reads it. Tools that
// translate glint scenes (the POV-Ray and Mitsuba exporters) read this instead of keeping copies
// of the schemas: `glint info --json --resolve`.
#pragma once

#include "glint/frontend/builder.h"

namespace glint {

Json resolve_scene(const SceneDescription& d, const Registry& registry, const BuildOverrides& overrides);

}  // namespace glint
