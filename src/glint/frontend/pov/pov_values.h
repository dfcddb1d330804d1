// The values of POV-Ray's scene language: numbers, vectors, colours, strings and arrays, and the
// scene items an identifier can hold (objects, textures, pigments, finishes, ...).
//
// Geometry is kept in POV-Ray's own left-handed coordinates; the one mirror into glint's
// right-handed ones (z -> -z) happens when the scene is written out (pov_scene_writer.cpp).
#pragma once

#include "glint/contract/document.h"
#include "glint/math/math.h"

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace glint::pov {

// red green blue filter transmit
using Color5 = std::array<double, 5>;

// A color_map: (value, colour) entries in increasing value.
using ColorMap = std::vector<std::pair<double, Color5>>;

// The value pipeline of a noise pattern (wood, marble, granite, bozo) after POV-Ray's defaults.
struct PatternWave {
  Vec3 turbulence{0.0};  // per axis (turbulence <x, y, z>)
  int octaves = 6;
  double omega = 0.5, lambda = 2, frequency = 1, phase = 0;
  std::string wave;  // "" for the pattern's default
};

struct Pigment;

// A node of a POV-Ray function's body (docs/povray_import.md, "Functions"): a number, one of the
// function's parameters, an operator or math function (by glint's expression name) over its
// arguments, or a pigment read at the point its three arguments give.
struct FnNode {
  enum class Kind { Number, Param, Apply, Pigment };
  Kind kind = Kind::Number;
  double number = 0;
  int param = 0;
  std::string op;  // Apply: + - * / neg ! < <= > >= == != && || ?: or a function's name, or
                   // "template": `text` in glint's syntax, $0, $1... standing for the arguments
  std::string text;
  std::vector<std::shared_ptr<const FnNode>> args;
  std::shared_ptr<const Pigment> pigment;
  int channel = 0;  // Pigment: 0 red, 1 green, 2 blue, 3 gray
};

// A declared function: a float function of its parameters, or one of a pigment (a colour of the
// point) or of a pattern (its value, in the pigment's red).
struct Function {
  std::vector<std::string> params;
  std::shared_ptr<const FnNode> body;  // of a POV-Ray internal function: a template over its params
  std::shared_ptr<const Pigment> pigment;
  bool pattern = false;
};

// A function's body as glint expression text over the parameter names; `input` numbers each
// pigment the body reads (the texture's inputs).
std::string function_text(const FnNode& n, const std::vector<std::string>& params,
                          const std::function<int(const FnNode&)>& input);

struct Pigment {
  std::string pattern;  // "" for a plain colour; "checker", "wood", ...
  std::shared_ptr<const FnNode> function;  // the function pattern's body, over x, y, z
  Color5 color{0, 0, 0, 0, 0};
  std::vector<std::shared_ptr<const Pigment>> entries;  // the pattern's colours, in order
  std::shared_ptr<const ColorMap> color_map;  // mapped patterns (gradient and the noise patterns)
  // Or pigments in place of the colours (pigment_map); the pigment's transforms move them too.
  // For average, the values are the pigments' weights.
  std::vector<std::pair<double, std::shared_ptr<const Pigment>>> pigment_map;
  Vec3 gradient{1, 0, 0};                     // gradient's direction
  PatternWave wave;
  Vec3 brick_size{8, 3, 4.5};
  Vec3 form{-1, 1, 0};  // crackle's
  double metric = 2, offset = 0;
  bool solid = false;
  double agate_turb = 1;
  double arms = 1;  // spiral1's
  double mortar = 0.5;
  // mandel, julia and magnet: the set, formula (0 power, 1 and 2 magnet), Julia constant and colourings.
  struct Fractal {
    bool julia = false;
    int formula = 0, exponent = 2, iterations = 0;
    double c_re = 0, c_im = 0;
    int interior = 0, exterior = 1;
    double interior_factor = 1, exterior_factor = 1;
  } fractal;
  // image_map: the file found, how its values decode, the projection and the transparency it adds.
  struct ImageMap {
    std::string file;
    double gamma = 0;  // 0: as the file says
    bool srgb = false;  // gamma srgb
    int map_type = 0, interpolate = 0;
    bool once = false, alpha = false;  // alpha: the file has an alpha channel (transmit 1 - alpha)
    double filter_all = 0, transmit_all = 0;
  } image;
  Mat4 transform{1.0};  // pattern space -> the space the pigment is written in
  SourceLocation where;
};

// A sky_sphere: its pigments from the bottom up (evaluated at the unit direction) and its own
// transforms.
struct SkySphere {
  std::vector<std::shared_ptr<const Pigment>> pigments;
  Mat4 transform{1.0};
};

struct Finish {
  Vec3 ambient{0.1};
  Vec3 emission{0.0};
  double diffuse = 0.6, brilliance = 1, phong = 0, phong_size = 40, specular = 0, roughness = 0.05;
  double metallic = 0, crand = 0;
  Vec3 reflection_min{0.0}, reflection_max{0.0};
  bool fresnel = false, conserve_energy = false;
  double reflection_falloff = 1, reflection_exponent = 1, reflection_metallic = 0;
  double refraction = 0, ior = 0;  // the pre-3.5 refraction in finish; 0: not given
  SourceLocation where;
};

struct Interior {
  double ior = 1;
  double fade_distance = 0, fade_power = 0;
  Vec3 fade_color{0.0};
  bool caustics_or_dispersion = false;  // given and not translatable
  SourceLocation where;
};

// normal { PATTERN amount ... }: the pattern (its values, placement and wave) and the depth.
struct Normal {
  Pigment pattern;
  double amount = 0.5;
  double accuracy = 0.02;  // the pattern-space distance POV-Ray differences the pattern over
  SourceLocation where;
};

struct Texture {
  std::shared_ptr<const Pigment> pigment;  // null: black
  Finish finish;
  std::shared_ptr<const Normal> normal;    // null: the surface's own normal
  Mat4 transform{1.0};                     // applied after the pigment's own
  // A layered texture (texture { } texture { }...): its layers from the bottom up, each seen
  // through `transform`; the fields above are then unused.
  std::vector<std::shared_ptr<const Texture>> layers;
  // A texture pattern (texture { checker texture { } texture { } }): the pattern and its two
  // textures, each seen through `transform`.
  std::string pattern;
  std::vector<std::shared_ptr<const Texture>> entries;
  SourceLocation where;
};

// material { texture {...} interior {...} }
struct Material {
  std::shared_ptr<const Texture> texture;
  std::optional<Interior> interior;
};

struct Light;

struct Object {
  // A glint shape type ("sphere", "box", "mesh", ...) or a CSG operation ("union", "merge",
  // "intersection", "difference", "clip").
  std::string type;
  Json params = Json::object();  // the shape's parameters in POV-Ray object space
  std::vector<std::shared_ptr<const Object>> children;
  std::vector<std::shared_ptr<const Light>> lights;  // light sources inside a CSG
  Mat4 transform{1.0};                                // object space -> world (POV-Ray space)
  std::shared_ptr<const Texture> texture;             // null: its CSG's, else the #default one
  Mat4 texture_to_object{1.0};                        // where the texture's space sits in object space
  std::optional<Interior> interior;
  bool inverse = false, no_shadow = false, no_image = false, no_reflection = false;
  // Objects whose inside keeps this one's surface (clipped_by), in this object's space; the
  // object becomes a "clip" CSG of itself and them when its block ends.
  std::vector<std::shared_ptr<const Object>> clipped_by;
  std::shared_ptr<const FnNode> function;  // an isosurface's, over x, y, z
  SourceLocation where;
};

struct Light {
  Vec3 location{0.0};
  Color5 color{1, 1, 1, 0, 0};
  std::string kind = "point";  // point, spotlight, parallel
  Vec3 point_at{0, 0, 1};
  double radius = 30, falloff = 45, tightness = 0;
  bool shadowless = false, parallel = false;
  bool media_attenuation = false;  // dimmed by the fog on its way (refused with a fog)
  double fade_distance = 0, fade_power = 0;
  // area_light: a grid of size1 x size2 points spanning axis1 and axis2 (size 1 x 1: none).
  Vec3 axis1{0.0}, axis2{0.0};
  int size1 = 1, size2 = 1, adaptive = 100;
  bool jitter = false, circular = false, orient = false, area_illumination = false;
  std::shared_ptr<const Object> looks_like;  // drawn at the light, casting no shadow
  Mat4 transform{1.0};
  SourceLocation where;
};

struct Camera {
  std::string kind = "perspective";
  Vec3 location{0, 0, 0}, direction{0, 0, 1}, up{0, 1, 0}, right{1.33, 0, 0}, sky{0, 1, 0};
  std::optional<Vec3> look_at;
  std::optional<double> angle, vertical_angle;
  int cylinder_type = 1;  // 1 to 4, for the cylinder camera
  bool right_or_up_given = false;  // an orthographic camera's view is then their size
  double aperture = 0;
  std::optional<Vec3> focal_point;
  Mat4 transform{1.0};
  SourceLocation where;
};

struct Array;

// One value of the language.
struct Value {
  enum class Type {
    Float, Vector, Color, String, Array, Object, Texture, Pigment, Finish, Normal, Interior, Material, Light, Camera,
    Transform, ColorMap, SkySphere, Function,
    Unsupported,  // declared from a feature glint does not translate: an error only where it is used
  };
  Type type = Type::Float;
  double f = 0;
  std::vector<double> v;  // Vector: 2 to 5 components; Color: 5 (r g b f t)
  std::string s;  // String: the text; Unsupported: the feature
  SourceLocation where;  // Unsupported: where it was declared
  std::shared_ptr<Array> array;  // shared: `#declare A[i] = ...` changes the array in place
  std::shared_ptr<const Object> object;
  std::shared_ptr<const Texture> texture;
  std::shared_ptr<const Pigment> pigment;
  std::shared_ptr<const Finish> finish;
  std::shared_ptr<const Normal> normal;
  std::shared_ptr<const Interior> interior;
  std::shared_ptr<const Material> material;
  std::shared_ptr<const Light> light;
  std::shared_ptr<const Camera> camera;
  std::shared_ptr<const ColorMap> color_map;
  std::shared_ptr<const SkySphere> sky_sphere;
  std::shared_ptr<const Function> function;
  Mat4 transform{1.0};

  static Value number(double x) { Value r; r.f = x; return r; }
  static Value vector(std::vector<double> c) { Value r; r.type = Type::Vector; r.v = std::move(c); return r; }
  static Value color(const Color5& c) { Value r; r.type = Type::Color; r.v.assign(c.begin(), c.end()); return r; }
  static Value string(std::string x) { Value r; r.type = Type::String; r.s = std::move(x); return r; }
  bool is_numeric() const { return type == Type::Float || type == Type::Vector || type == Type::Color; }
};

struct Array {
  std::vector<int> sizes;                      // one per dimension
  std::vector<std::optional<Value>> items;     // row-major
};

// What a value is called in messages: "float", "vector", "object", ...
const char* type_name(Value::Type t);

}  // namespace glint::pov
