// The parser of POV-Ray 3.7's scene description language. It runs the language as POV-Ray does,
// while reading (directives, macros, loops, expressions), and collects the scene's items: the
// camera, lights, objects and settings. pov_scene.h turns those into a glint scene document.
//
// One class, in files by job: pov_language.cpp (token stream, directives, identifiers, macros),
// pov_expressions.cpp (float, vector, colour and string expressions), pov_objects.cpp (shapes,
// CSG, object modifiers), pov_textures.cpp (texture, pigment, finish, interior) and
// pov_scene_items.cpp (camera, lights, global settings, background).
#pragma once

#include "glint/frontend/pov/pov_lexer.h"
#include "glint/frontend/pov/pov_values.h"

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace glint::pov {

struct Options {
  std::vector<std::filesystem::path> include_dirs;  // searched after the scene's own folder
  bool lenient = false;                             // unsupported features: warn and drop
  double clock = 0;
  int image_width = 320, image_height = 240;        // image_width/image_height in the scene
  uint64_t max_steps = 20'000'000;                  // tokens read before a scene counts as runaway
};

// A feature glint does not translate. In lenient mode it becomes a warning and the item is
// dropped; otherwise it is the scene's error.
class Unsupported : public SceneError {
 public:
  // deferrable: a #declare of it may wait for a use (false for a function with side effects,
  // such as trace() filling in its normal: skipping it would change what the scene does).
  Unsupported(const SourceLocation& where, const std::string& message, bool deferrable = true)
      : SceneError(where, message), deferrable_(deferrable) {}
  bool deferrable() const { return deferrable_; }

 private:
  bool deferrable_;
};

// One fog block (docs/povray_model.md section 8, "Fog").
struct FogBlock {
  Color5 color{0, 0, 0, 0, 0};
  double distance = 0;  // 0: POV-Ray treats the fog as off
  bool ground = false;  // fog_type 2
  double offset = 0, altitude = 0;
  Vec3 up{0, 1, 0};
  SourceLocation where;
};

// What a scene file says, once run.
struct ParsedScene {
  std::optional<Camera> camera;
  std::vector<std::shared_ptr<const Light>> lights;
  std::vector<std::shared_ptr<const Object>> objects;
  Color5 background{0, 0, 0, 0, 0};
  std::optional<SourceLocation> sky_sphere;  // given
  std::vector<FogBlock> fogs;
  std::vector<std::shared_ptr<const Pigment>> sky_pigments;  // a sky_sphere's pigments, bottom up, unless plain
  Mat4 sky_transform{1.0};                     // the sky_sphere's own transforms
  std::optional<double> assumed_gamma;
  double version = 3.7;
  int number_of_waves = 10;  // ripples' wave sources
  bool version_given = false;
  int max_trace_level = 5;
  double adc_bailout = 1.0 / 255;
  Vec3 ambient_light{1.0};
  std::vector<std::string> messages;  // #warning, #debug and lenient drops: "file:line: text"
  std::vector<std::filesystem::path> inputs;  // every file read
};

// While a directive reads its own arguments, a directive that follows them in the same file must
// wait: it is the next statement, not part of the argument (`#include "a.inc" #include "b.inc"`
// would otherwise run b.inc first). Directives inside macros the arguments call still run.
struct DirectiveGuard {
  size_t& guard;
  size_t saved;
  DirectiveGuard(size_t& g, size_t frames) : guard(g), saved(g) { guard = frames; }
  ~DirectiveGuard() { guard = saved; }
};

class Parser {
 public:
  explicit Parser(Options options) : options_(std::move(options)) {}
  // Runs the scene file. Throws SceneError (file and line) on a syntax or type error, an
  // unknown identifier, #error, a runaway loop or recursion, or (unless lenient) Unsupported.
  ParsedScene parse_file(const std::filesystem::path& path);
  ParsedScene parse_text(const std::string& text, const std::string& name, const std::filesystem::path& dir);

 private:
  // ---- pov_language.cpp: tokens, directives, identifiers, macros
  struct Block {
    enum Kind { If, Else, While, For, Switch } kind;
    explicit Block(Kind k, int l = 0) : kind(k), line(l) {}
    int line = 0;      // of the directive that opened it
    size_t start = 0;  // While/For: the token after the condition's ')' to loop back to
    size_t condition = 0;
    std::string counter;
    double end = 0, step = 1;
  };
  struct Scope {
    std::map<std::string, Value> values;
    // A macro parameter given a bare identifier stands for it: #declare of the parameter sets
    // the caller's identifier (POV-Ray passes identifiers by reference).
    std::map<std::string, std::string> references;
  };
  struct Frame {
    std::shared_ptr<const TokenFile> file;
    size_t pos = 0;
    bool is_macro = false, standard_include = false, opens_scope = false;
    std::vector<Block> blocks;
    std::filesystem::path dir;
  };
  struct Macro {
    std::shared_ptr<const TokenFile> file;
    size_t body = 0;
    std::vector<std::string> params;
    std::filesystem::path dir;
    int line = 0;
  };

  // One level of the parser's recursive descent: an expression inside an expression, or a
  // directive run while another reads its argument. Past kMax levels the scene is refused where
  // the stack would otherwise overflow; no real scene nests half so deep.
  struct Nesting {
    static constexpr int kMax = 256;
    Parser& parser;
    Nesting(Parser& p, const char* what);
    ~Nesting() { --parser.nesting_; }
  };

  void run();
  const Token& peek();  // runs directives and expands macros until a plain token is next
  Token next();
  bool expand_macro();
  void comma() { accept(","); }  // POV-Ray lets most commas between parameters out
  const Token& raw_peek() const { return frames_.back().file->tokens[frames_.back().pos]; }
  Token raw_next();
  SourceLocation here() const;
  [[noreturn]] void fail(const std::string& message) const;
  [[noreturn]] void fail_at(const Token& t, const std::string& message) const;
  [[noreturn]] void unsupported(const std::string& feature) const;
  void expect(const char* symbol);
  bool accept(const char* symbol);
  bool accept_word(const char* word);
  std::string expect_identifier();
  void count_step();
  SourceLocation here_of(const Token& t) const;
  void skip_balanced();                 // raw: a keyword's { ... }
  void drop(const std::string& feature);  // lenient: a warning; else Unsupported
  void drop_block_or_refuse(const SourceLocation& where, const std::string& feature);

  void directive(const Token& t);
  void declare(bool local);
  bool starts_item(const Token& t) const;
  void store(const Token& name, const std::vector<int>& index, Value value, bool local);
  double condition();  // a directive's (condition), not running the directives after it
  void include(const std::string& name, const SourceLocation& where);
  void file_directive(const std::string& d);  // #fopen, #fclose, #read, #write (pov_file_io.cpp)
  void push_file(std::shared_ptr<const TokenFile> file, const std::filesystem::path& dir, bool standard);
  void if_directive(bool taken, int line);
  void skip_branch(bool to_end_only);
  void end_directive();
  void while_directive(size_t at, int line);
  void for_directive(int line);
  void switch_directive(int line);
  void macro_definition();
  void call_macro(const std::string& name, const Macro& m);
  void message_directive(const std::string& kind);
  void default_directive();
  void pop_frame();

  const Value* lookup(const std::string& name) const;
  Value* lookup_mutable(const std::string& name);
  void assign(const std::string& name, Value value, bool local);
  bool is_defined(const std::string& name) const;
  const Value& identifier_value(const Token& t);
  std::optional<Value> base_value(Value::Type type);
  bool raw_peek_after_is(const char* symbol) const;
  Value parse_rvalue();
  void skip_rvalue();

  // ---- pov_expressions.cpp
  Value expression();          // any value (numbers, strings, items by identifier)
  double float_expr();
  bool starts_float(const Token& t) const;
  Vec3 vector_expr();           // a float promotes to <f, f, f>
  std::vector<double> vector_n(size_t n);
  Color5 color_expr();          // `color ...`, `rgb ...`, an identifier, a float or vector
  std::string string_expr();
  Value conditional();
  Value logical_or();
  Value logical_and();
  Value comparison();
  Value additive();
  Value multiplicative();
  Value unary();
  Value postfix(Value v);
  Value primary();
  Value vector_literal();
  std::vector<double> number_list();  // <a, b, c, ...> of any length
  bool vector_follows() const;
  Value color_literal(bool bare_float_is_rgb);
  double float_expr_additive();
  Value builtin(const std::string& name, bool& found);
  Value array_value();
  std::vector<double> as_vector(const Value& v, size_t n) const;
  double as_float(const Value& v) const;

  // ---- pov_functions.cpp
  Value function_value();  // at `function`
  std::shared_ptr<const FnNode> function_body(const std::vector<std::string>& params);
  std::shared_ptr<const FnNode> fn_condition(const std::vector<std::string>& ps);
  std::shared_ptr<const FnNode> fn_binary(const std::vector<std::string>& ps, int level);
  std::shared_ptr<const FnNode> fn_unary(const std::vector<std::string>& ps);
  std::shared_ptr<const FnNode> fn_primary(const std::vector<std::string>& ps);
  std::vector<std::shared_ptr<const FnNode>> fn_arguments(const std::vector<std::string>& ps);
  double call_function(const Function& f, const Token& at);  // at '(' after its name
  void isosurface_body(Object& o);
  void superellipsoid_body(Object& o);
  void blob_body(Object& o);  // pov_blob.cpp
  void lathe_body(Object& o);  // pov_lathe.cpp

  // ---- pov_objects.cpp
  bool is_object_keyword(const std::string& word) const;
  std::shared_ptr<const Object> object_item();  // at the keyword
  std::shared_ptr<Object> shape(const std::string& keyword);
  std::shared_ptr<Object> csg(const std::string& op);
  void polygon_points(Object& o);
  void triangles(Object& o, bool smooth);
  void set_mesh_normals(Object& o, bool smooth);
  void mesh_body(Object& o);
  void mesh2_body(Object& o);
  bool peek_after_comma_is_vector();
  void bicubic_patch_body(Object& o);
  void polynomial_body(Object& o, const std::string& keyword);
  void text_body(Object& o);
  std::filesystem::path find_file(const std::string& name, bool* standard = nullptr) const;
  void object_modifiers(Object& o);
  void clipped_by(Object& o);
  void prism_body(Object& o);
  void apply_clipping(Object& o);
  bool transform_modifier(Mat4& m);
  Mat4 transform_block();
  void skip_block();  // a { ... } glint ignores
  void skip_to_close();

  // ---- pov_textures.cpp
  std::shared_ptr<const Texture> texture_block();
  std::shared_ptr<const Pigment> pigment_block(const Pigment* base = nullptr);  // starting from base
  std::shared_ptr<const Pigment> changed_pigment(const Pigment* base, const Mat4& seen);
  void pigment_body(Pigment& p);
  void block_entries(Pigment& p);
  bool is_block_entry(const Token& t);
  std::shared_ptr<const ColorMap> color_map_block();
  std::vector<std::pair<double, std::shared_ptr<const Pigment>>> pigment_map_block(bool weights = false);
  void finish_block(Finish& f);
  std::shared_ptr<const Normal> normal_block();  // null for an empty block
  bool wave_modifier(Pigment& p, const Token& k);
  void fractal_header(Pigment& p);
  void image_map_block(Pigment::ImageMap& m);
  void fractal_modifier(Pigment& p, const Token& k);
  Interior interior_block();
  void material_block(Object& o);
  void attach_texture(Object& o, std::shared_ptr<const Texture> t);
  static // A copy of the top layer, put in its place, to change (pigment, finish or normal).
  Texture& top_layer(Texture& layered);
  void add_layer(Texture& layered, std::shared_ptr<const Texture> t);  // on top; flattens
  std::shared_ptr<const Texture> default_texture() const;

  // ---- pov_scene_items.cpp
  Camera camera_block();
  std::shared_ptr<const Light> light_block();
  int grid_count(const std::string& keyword);
  bool optional_switch();
  void global_settings();
  void background();
  void fog();
  void sky_sphere();
  SkySphere sky_sphere_block();  // at '{'; ends after '}'
  void top_level_item();

  Options options_;
  ParsedScene scene_;
  std::filesystem::path scene_dir_;
  std::vector<std::shared_ptr<const TokenFile>> files_;
  std::map<std::string, std::shared_ptr<const TokenFile>> include_cache_;
  std::vector<Frame> frames_;
  std::vector<Scope> scopes_;  // [0]: the global scope
  std::map<std::string, Macro> macros_;
  std::shared_ptr<Texture> default_texture_;
  std::map<int, uint64_t> random_streams_;
  std::vector<Vec3> mesh_normals_;  // the corner normals of the mesh being read
  int macro_depth_ = 0;
  int nesting_ = 0;     // primary() and directive() calls open: see Nesting in pov_language.cpp
  int no_greater_ = 0;  // inside <...> a '>' ends the vector, not a comparison
  size_t directive_guard_ = 0;  // directives in frames up to this depth wait (DirectiveGuard)
  // File I/O: what the scene wrote (kept here, never written to disk), and the open handles.
  struct OpenFile {
    std::string name;
    bool reading = false;
    std::string text;  // reading: the file's text
    size_t pos = 0;
  };
  std::map<std::string, std::string> written_;
  std::map<std::string, OpenFile> open_files_;
  uint64_t steps_ = 0;
};

}  // namespace glint::pov
