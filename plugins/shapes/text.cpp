// Extruded text from a TrueType font (POV-Ray's text object): the glyphs' outlines, read with
// FreeType and flattened to within `tolerance` of their curves, make the side walls; their caps
// are triangulated by ear clipping. One em of the font is one unit; the text starts at the
// origin with the first glyph's left edge (as POV-Ray places it), runs along +x on the baseline
// y = 0, its face in the plane z = 0 and its back at z = -thickness (away from a camera on +z).
// The walls keep the curves' normals.
#include "polygon_triangulation.h"

#include "glint/contract/plugin.h"
#include "glint/kits/geometry/triangle_mesh.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

namespace glint {
namespace {

// A piece of an outline between two points, with the unit tangent along the outline at each end.
struct Edge {
  Vec2 a, b, ta, tb;
};
using Contour = std::vector<Edge>;

// Collects a glyph's contours from FreeType's outline walk, flattening its curves.
struct OutlineWalk {
  double tolerance;  // in font units
  std::vector<Contour> contours;
  Vec2 pen{0.0};

  static Vec2 at(const FT_Vector* v) { return Vec2(double(v->x), double(v->y)); }
  void add(const Vec2& a, const Vec2& b, const Vec2& ta, const Vec2& tb) {
    if (glm::length(b - a) > 0) contours.back().push_back({a, b, ta, tb});
  }
  static Vec2 unit(const Vec2& v, const Vec2& fallback) {
    const double l = glm::length(v);
    return l > 0 ? v / l : fallback;
  }
  // A Bezier curve through its control points, in segments short enough that the chords stay
  // within tolerance: |B''| / 8 / n^2 <= tolerance.
  void curve(const std::vector<Vec2>& c) {
    const int order = int(c.size()) - 1;
    double bend = 0;
    for (size_t i = 0; i + 2 < c.size(); ++i) bend = std::max(bend, glm::length(c[i] - 2.0 * c[i + 1] + c[i + 2]));
    const double second = order * (order - 1) * bend;
    const int n = std::clamp(int(std::ceil(std::sqrt(second / (8 * tolerance)))), 1, 256);
    auto point = [&](double t) {
      std::vector<Vec2> q(c);
      for (int k = order; k > 0; --k)
        for (int i = 0; i < k; ++i) q[size_t(i)] = (1 - t) * q[size_t(i)] + t * q[size_t(i + 1)];
      return q[0];
    };
    auto tangent = [&](double t) {
      std::vector<Vec2> q(c);
      for (int k = order; k > 1; --k)
        for (int i = 0; i < k; ++i) q[size_t(i)] = (1 - t) * q[size_t(i)] + t * q[size_t(i + 1)];
      return unit(q[1] - q[0], unit(c.back() - c.front(), Vec2(1, 0)));
    };
    Vec2 prev = c.front(), prev_t = tangent(0);
    for (int i = 1; i <= n; ++i) {
      const double t = double(i) / n;
      const Vec2 p = i == n ? c.back() : point(t), tp = tangent(t);
      add(prev, p, prev_t, tp);
      prev = p;
      prev_t = tp;
    }
    pen = c.back();
  }

  static int move_to(const FT_Vector* to, void* user) {
    auto* w = static_cast<OutlineWalk*>(user);
    w->contours.emplace_back();
    w->pen = at(to);
    return 0;
  }
  static int line_to(const FT_Vector* to, void* user) {
    auto* w = static_cast<OutlineWalk*>(user);
    const Vec2 b = at(to), t = unit(b - w->pen, Vec2(1, 0));
    w->add(w->pen, b, t, t);
    w->pen = b;
    return 0;
  }
  static int conic_to(const FT_Vector* control, const FT_Vector* to, void* user) {
    auto* w = static_cast<OutlineWalk*>(user);
    w->curve({w->pen, at(control), at(to)});
    return 0;
  }
  static int cubic_to(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
    auto* w = static_cast<OutlineWalk*>(user);
    w->curve({w->pen, at(c1), at(c2), at(to)});
    return 0;
  }
};

std::vector<Vec2> points_of(const Contour& c) {
  std::vector<Vec2> p;
  for (const Edge& e : c) p.push_back(e.a);
  return p;
}

Contour reversed(const Contour& c) {
  Contour r;
  for (auto it = c.rbegin(); it != c.rend(); ++it) r.push_back({it->b, it->a, -it->tb, -it->ta});
  return r;
}

// Appends one glyph's walls and caps, its outline in font units, scaled by `scale` and moved by
// `origin`. Outlines are told from holes by how deeply they nest (TrueType and PostScript fonts
// wind them differently); outlines are made counter-clockwise, holes clockwise.
void add_glyph(std::vector<Contour> contours, double scale, const Vec3& origin, double thickness, MeshData& mesh) {
  contours.erase(std::remove_if(contours.begin(), contours.end(), [](const Contour& c) { return c.size() < 3; }),
                 contours.end());
  const size_t n = contours.size();
  std::vector<std::vector<Vec2>> loops(n);
  for (size_t i = 0; i < n; ++i) loops[i] = points_of(contours[i]);
  std::vector<int> depth(n, 0);
  std::vector<std::vector<size_t>> inside_of(n);  // the contours that contain contour i
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j)
      if (i != j && std::abs(signed_area2(loops[j])) > std::abs(signed_area2(loops[i])) &&
          inside_loop(loops[j], loops[i][0])) {
        ++depth[i];
        inside_of[i].push_back(j);
      }
  for (size_t i = 0; i < n; ++i) {
    const bool hole = depth[i] % 2 == 1;
    if ((signed_area2(loops[i]) > 0) == hole) {
      contours[i] = reversed(contours[i]);
      loops[i] = points_of(contours[i]);
    }
  }
  auto place = [&](const Vec2& p, double z) { return origin + Vec3(p.x * scale, p.y * scale, z); };
  // Walls: each edge a quad whose normals are the outline's at its ends (outward: to the right).
  for (const Contour& c : contours)
    for (const Edge& e : c) {
      const uint32_t base = uint32_t(mesh.positions.size());
      for (const auto& [p, t] : {std::pair{e.a, e.ta}, std::pair{e.b, e.tb}}) {
        for (const double z : {0.0, -thickness}) {
          mesh.positions.push_back(place(p, z));
          mesh.normals.emplace_back(t.y, -t.x, 0.0);
        }
      }
      // base: a front, a back; base + 2: b front, b back.
      for (const uint32_t k : {base, base + 1, base + 3, base, base + 3, base + 2}) mesh.indices.push_back(k);
    }
  // Caps: each outline with the holes directly inside it.
  for (size_t i = 0; i < n; ++i) {
    if (depth[i] % 2 == 1) continue;
    std::vector<std::vector<Vec2>> holes;
    for (size_t j = 0; j < n; ++j)
      if (depth[j] == depth[i] + 1 && std::find(inside_of[j].begin(), inside_of[j].end(), i) != inside_of[j].end())
        holes.push_back(loops[j]);
    std::vector<Vec2> pts = loops[i];
    for (const auto& h : holes) pts.insert(pts.end(), h.begin(), h.end());
    const auto triangles = triangulate_polygon(loops[i], holes);
    for (const auto& [z, normal] : {std::pair{0.0, 1.0}, std::pair{-thickness, -1.0}}) {
      const uint32_t base = uint32_t(mesh.positions.size());
      for (const Vec2& p : pts) {
        mesh.positions.push_back(place(p, z));
        mesh.normals.emplace_back(0.0, 0.0, normal);
      }
      for (const auto& t : triangles) {
        if (normal > 0) {
          for (uint32_t k : t) mesh.indices.push_back(base + k);
        } else {
          for (uint32_t k : {t[0], t[2], t[1]}) mesh.indices.push_back(base + k);
        }
      }
    }
  }
}

// The characters of a UTF-8 string; a byte that does not start a well-formed sequence is taken
// as Latin-1 (POV-Ray's older scenes).
std::vector<uint32_t> code_points(const std::string& s) {
  std::vector<uint32_t> out;
  for (size_t i = 0; i < s.size();) {
    const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char c = byte(i);
    const size_t extra = c >= 0xC2 && c < 0xE0 ? 1 : c >= 0xE0 && c < 0xF0 ? 2 : c >= 0xF0 && c < 0xF5 ? 3 : 0;
    uint32_t cp = extra ? c & (0x3F >> extra) : c;
    bool ok = extra > 0 && i + extra < s.size();
    for (size_t k = 1; ok && k <= extra; ++k) {
      ok = (byte(i + k) & 0xC0) == 0x80;
      cp = (cp << 6) | (byte(i + k) & 0x3F);
    }
    out.push_back(ok ? cp : c);
    i += ok ? extra + 1 : 1;
  }
  return out;
}

MeshData text_mesh(const Params& p) {
  const std::filesystem::path font = p.get_path("font");
  const double thickness = p.get_float("thickness"), tolerance = p.get_float("tolerance");
  const Vec3 offset = p.get_vec3("offset");
  FT_Library library;
  if (FT_Init_FreeType(&library)) p.fail("font", "FreeType could not start");
  struct Release {
    FT_Library l;
    FT_Face f = nullptr;
    ~Release() {
      if (f) FT_Done_Face(f);
      FT_Done_FreeType(l);
    }
  } release{library};
  if (FT_New_Face(library, font.c_str(), 0, &release.f))
    p.fail("font", "\"" + font.string() + "\" is not a font FreeType can read");
  FT_Face face = release.f;
  if (!FT_IS_SCALABLE(face) || face->units_per_EM == 0) p.fail("font", "\"" + font.string() + "\" has no outlines");
  const double em = face->units_per_EM;
  MeshData mesh;
  Vec3 pen(0.0);
  FT_UInt previous = 0;
  bool first = true;
  for (const uint32_t cp : code_points(p.get_string("text"))) {
    const FT_UInt glyph = FT_Get_Char_Index(face, cp);
    if (previous && glyph && FT_HAS_KERNING(face)) {
      FT_Vector kern;
      if (!FT_Get_Kerning(face, previous, glyph, FT_KERNING_UNSCALED, &kern)) pen.x += double(kern.x) / em;
    }
    if (FT_Load_Glyph(face, glyph, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP))
      p.fail("text", "the font cannot draw character U+" + std::to_string(cp));
    if (face->glyph->format == FT_GLYPH_FORMAT_OUTLINE) {
      OutlineWalk walk{tolerance * em, {}, Vec2(0.0)};
      FT_Outline_Funcs funcs{};
      funcs.move_to = &OutlineWalk::move_to;
      funcs.line_to = &OutlineWalk::line_to;
      funcs.conic_to = &OutlineWalk::conic_to;
      funcs.cubic_to = &OutlineWalk::cubic_to;
      if (FT_Outline_Decompose(&face->glyph->outline, &funcs, &walk)) p.fail("font", "a glyph's outline is broken");
      if (first) {
        // POV-Ray starts the text where the first glyph's outline starts, not at its pen.
        double left = kInfinity;
        for (const Contour& c : walk.contours)
          for (const Edge& e : c) left = std::min(left, e.a.x);
        if (left < kInfinity) pen.x -= left / em;
        first = false;
      }
      add_glyph(std::move(walk.contours), 1.0 / em, pen, thickness, mesh);
    }
    pen.x += double(face->glyph->advance.x) / em;
    pen += offset;
    previous = glyph;
  }
  return mesh;
}

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Shape>(
      Schema{"shape", "text",
             "Extruded text from a TrueType or OpenType font (POV-Ray's text), tessellated within a tolerance.",
             {
                 {"font", ParamType::Path, Default::none(), "The font file (.ttf, .ttc: its first font, .otf)"},
                 {"text", ParamType::String, Default::none(), "The characters, UTF-8"},
                 {"thickness", ParamType::Float, 1.0, "Depth of the extrusion, toward -z", Range::positive()},
                 {"offset", ParamType::Vec3, Default::vec(0, 0, 0), "Extra step after each character"},
                 {"tolerance", ParamType::Float, 2e-4, "Largest distance of the flattened outline from the curves, in ems",
                  Range::positive()},
             }},
      [](const Params& p) -> std::unique_ptr<Shape> {
        const MeshData mesh = text_mesh(p);
        if (mesh.indices.empty()) p.fail("text", "draws nothing (only spaces, or characters the font lacks)");
        return std::make_unique<TriangleMesh>(mesh, p.get_transform("transform"), p, "text", false, "text");
      });
}
