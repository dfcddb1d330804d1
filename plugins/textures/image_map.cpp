// POV-Ray's image_map: an image projected onto the object from its own frame, read texel by texel
// as POV-Ray reads it (docs/povray_model.md section 5, "image_map"), not filtered over the pixel
// the way the uv-mapped image texture is. planar: the image fills the unit square of the xy plane
// and tiles it; spherical and cylindrical: longitude atan2(z, x) across, latitude (or y, one unit
// tall) up. The texture gives the colour, or what a POV-Ray pigment's filter and transmit make of
// it: the light let through unbent (colour times filter, plus transmit) or the opacity.
#include "glint/contract/plugin.h"
#include "glint/math/transform.h"
#include "glint/render/image_library.h"
#include "glint/render/png_file.h"

namespace glint {
namespace {

enum class Mapping { Planar, Spherical, Cylindrical };
enum class Interpolation { None, Bilinear, NormalizedDistance };
enum class Output { Color, Transmit, Opacity };

struct Texel {
  Color color{0.0};
  double transmit = 0;  // from the alpha channel: 1 - alpha
};

class ImageMap final : public Texture {
 public:
  explicit ImageMap(const Params& p)
      : transform_(p.get_transform("transform")),
        mapping_(p.get_string("mapping") == "spherical"     ? Mapping::Spherical
                 : p.get_string("mapping") == "cylindrical" ? Mapping::Cylindrical
                                                            : Mapping::Planar),
        interpolation_(p.get_string("interpolate") == "bilinear"              ? Interpolation::Bilinear
                       : p.get_string("interpolate") == "normalized_distance" ? Interpolation::NormalizedDistance
                                                                              : Interpolation::None),
        output_(p.get_string("output") == "transmit"  ? Output::Transmit
                : p.get_string("output") == "opacity" ? Output::Opacity
                                                      : Output::Color),
        once_(p.get_bool("once")),
        filter_(p.get_float("filter_all")),
        transmit_(p.get_float("transmit_all")) {
    const std::filesystem::path path = p.get_path("file");
    Image image;
    try {
      image = image_library().read(path);
    } catch (const std::exception& e) {
      p.fail("file", e.what());
    }
    if (image.width < 1 || image.height < 1 || image.channels < 1) p.fail("file", "holds no pixels");
    width_ = image.width;
    height_ = image.height;
    std::string decode = p.get_string("decode");
    double gamma = p.has("gamma") ? p.get_float("gamma") : 0.0;
    if (decode == "file") {
      // What the file says, as POV-Ray 3.7 reads it: a PNG's gAMA chunk, or else sRGB (measured
      // on 8-bit, palette and gAMA PNG files and on JPEG).
      const double file_gamma = path.extension() == ".png" || path.extension() == ".PNG" ? read_png_gamma(path) : 0;
      decode = "srgb";
      if (file_gamma > 0 && gamma == 0) gamma = file_gamma;
    }
    const double working = p.get_float("working_gamma");
    texels_.resize(size_t(width_) * height_);
    const int c = image.channels;
    const bool grey = c < 3, alpha = c == 2 || c >= 4;
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x) {
        Texel& t = texels_[size_t(y) * width_ + x];
        for (int k = 0; k < 3; ++k) {
          t.color[k] = to_linear(image.at(x, y, grey ? 0 : k), decode, gamma);
          if (working != 1) t.color[k] = std::pow(std::max(t.color[k], 0.0), 1 / working);
        }
        if (alpha) t.transmit = 1 - std::clamp(double(image.at(x, y, c == 2 ? 1 : 3)), 0.0, 1.0);
      }
  }

  Color evaluate(const Hit& hit) const override {
    const Vec3 q = transform_.inverse_point(hit.p_object);
    double s = 0, t = 0;
    if (!project(q, s, t)) return channel(Texel{Color(1.0), 1.0});  // outside a once map: clear
    // Texel coordinates: columns from the left, rows from the top (POV-Ray's +1e-10 nudge keeps a
    // point on a texel edge in the texel above and to the right).
    double u = std::fmod(s * width_, double(width_)) + 1e-10;
    double v = std::fmod(t * height_, double(height_)) + 1e-10;
    if (u < 0) u += width_;
    if (v < 0) v += height_;
    const double row = height_ - v;  // image row 0 is at t -> 1
    if (interpolation_ == Interpolation::None) return channel(texel(int(std::floor(u)), int(std::floor(row))));
    // The four texels around the point, their centres at half-integers.
    const double fu = u - 0.5, fr = row - 0.5;
    const int x0 = int(std::floor(fu)), y0 = int(std::floor(fr));
    const double a = fu - x0, b = fr - y0;
    double w[4];
    if (interpolation_ == Interpolation::Bilinear) {
      w[0] = (1 - a) * (1 - b), w[1] = a * (1 - b), w[2] = (1 - a) * b, w[3] = a * b;
    } else {
      // Normalised distance: each of the four weighed by one over its squared distance.
      const double d[4] = {a * a + b * b, (1 - a) * (1 - a) + b * b, a * a + (1 - b) * (1 - b),
                           (1 - a) * (1 - a) + (1 - b) * (1 - b)};
      for (int i = 0; i < 4; ++i)
        if (d[i] < 1e-12) return channel(texel(x0 + i % 2, y0 + i / 2));
      double sum = 0;
      for (int i = 0; i < 4; ++i) sum += w[i] = 1 / d[i];
      for (double& wi : w) wi /= sum;
    }
    Texel mixed;
    for (int i = 0; i < 4; ++i) {
      const Texel& ti = texel(x0 + i % 2, y0 + i / 2);
      mixed.color += w[i] * ti.color;
      mixed.transmit += w[i] * ti.transmit;
    }
    return channel(mixed);
  }

 private:
  static double to_linear(double v, const std::string& decode, double gamma) {
    if (gamma > 0) return std::pow(std::max(v, 0.0), gamma);
    if (decode == "linear") return v;
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  }

  // The point in the unit square of the image; false outside a once map.
  bool project(const Vec3& q, double& s, double& t) const {
    switch (mapping_) {
      case Mapping::Planar:
        s = q.x, t = q.y;
        return !once_ || (s >= 0 && s <= 1 && t >= 0 && t <= 1);
      case Mapping::Spherical:
      case Mapping::Cylindrical: {
        const double longitude = std::atan2(q.z, q.x) / (2 * kPi);
        s = longitude < 0 ? longitude + 1 : longitude;
        if (mapping_ == Mapping::Cylindrical) {
          t = q.y;
          return !once_ || (t >= 0 && t <= 1);
        }
        const double r = glm::length(q);
        t = r > 0 ? std::asin(std::clamp(q.y / r, -1.0, 1.0)) / kPi + 0.5 : 0.5;
        return true;
      }
    }
    return true;
  }

  const Texel& texel(int x, int y) const {
    x %= width_;
    y %= height_;
    if (x < 0) x += width_;
    if (y < 0) y += height_;
    return texels_[size_t(y) * width_ + x];
  }

  Color channel(const Texel& t) const {
    const double transmit = std::min(1.0, t.transmit + transmit_);
    switch (output_) {
      case Output::Color: return t.color;
      case Output::Transmit: return t.color * filter_ + Color(transmit);
      case Output::Opacity: return Color(1 - filter_ - transmit);
    }
    return t.color;
  }

  Transform transform_;
  Mapping mapping_;
  Interpolation interpolation_;
  Output output_;
  bool once_;
  double filter_, transmit_;
  int width_ = 0, height_ = 0;
  std::vector<Texel> texels_;
};

}  // namespace
}  // namespace glint

GLINT_PLUGIN(registry) {
  using namespace glint;
  registry.add<Texture>(
      Schema{"texture", "image_map",
             "POV-Ray's image_map: an image projected from the object's frame (planar, spherical or cylindrical) "
             "and read texel by texel, nearest or interpolated as POV-Ray does.",
             {
                 {"file", ParamType::Path, Default::required(), "The image (PNG, JPEG, TGA, EXR, ...)"},
                 {"decode", ParamType::String, "file",
                  "How the stored values become linear, unless gamma is given: as the file says (a PNG's gAMA "
                  "chunk, otherwise sRGB, as POV-Ray reads them), srgb or linear",
                  {},
                  {"file", "srgb", "linear"}},
                 {"gamma", ParamType::Float, Default::none(), "Decode with this power law instead",
                  Range::positive()},
                 {"working_gamma", ParamType::Float, 1.0,
                  "The decoded values are raised to 1 / this: a POV-Ray scene of assumed_gamma G works on "
                  "values so encoded",
                  Range::positive()},
                 {"mapping", ParamType::String, "planar",
                  "planar: the unit square of the xy plane, tiled; spherical: longitude and latitude about y; "
                  "cylindrical: longitude about y, one unit tall from y = 0",
                  {},
                  {"planar", "spherical", "cylindrical"}},
                 {"interpolate", ParamType::String, "none", "Between texels: none, bilinear or normalized_distance",
                  {}, {"none", "bilinear", "normalized_distance"}},
                 {"once", ParamType::Bool, false, "One copy of the image, clear outside it (planar and cylindrical)"},
                 {"filter_all", ParamType::Float, 0.0, "POV-Ray's filter all: light let through, tinted",
                  Range::closed(0, 1)},
                 {"transmit_all", ParamType::Float, 0.0, "POV-Ray's transmit all: light let through untinted",
                  Range::closed(0, 1)},
                 {"output", ParamType::String, "color",
                  "color; transmit: colour times filter plus transmit (an alpha channel adds 1 - alpha); opacity: "
                  "what is left",
                  {},
                  {"color", "transmit", "opacity"}},
                 {"transform", ParamType::Transform, Json::array(),
                  "Moves, turns or stretches the image's frame in object space (steps in the order written)"},
             }},
      [](const Params& p) { return std::make_unique<ImageMap>(p); });
}
