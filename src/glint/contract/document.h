// A scene document: the JSON tree of a scene file together with the file and line of every value,
// so that every later error can say where the offending value was written.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace glint {

using Json = nlohmann::json;

struct SourceLocation {
  std::string file;
  int line = 0;
  std::string str() const { return line > 0 ? file + ":" + std::to_string(line) : file; }
};

// Any error in a scene or its assets. what() is "file:line: message".
class SceneError : public std::runtime_error {
 public:
  SceneError(const SourceLocation& where, const std::string& message)
      : std::runtime_error(where.str() + ": " + message), where_(where), message_(message) {}
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

// Scene files nest arrays and objects this deep at most: deeper is an error, not a deep recursion.
inline constexpr size_t kMaxJsonDepth = 256;
// How deep arrays and objects nest in value (0 for a number or string), counted without recursion.
size_t nesting_depth(const Json& value);

class Document {
 public:
  // Throws SceneError naming the file and line of a syntax error.
  static std::shared_ptr<Document> parse_file(const std::filesystem::path& path);
  static std::shared_ptr<Document> parse_string(const std::string& text, const std::string& name,
                                                const std::filesystem::path& base_dir = ".");
  // A document another front end built in memory (glTF): every value is located at `name`
  // until locate() says more precisely where it came from.
  static std::shared_ptr<Document> from_json(Json root, const std::string& name,
                                             const std::filesystem::path& base_dir = ".");

  const Json& root() const { return root_; }
  const std::filesystem::path& base_dir() const { return base_dir_; }
  const std::string& name() const { return name_; }
  SourceLocation location(const Json& node) const;

  // Applies "a.b.c=value" from the command line; value is JSON, or a bare string.
  void apply_override(const std::string& assignment);
  // Locates node and every value inside it at `where` (a node of this document's tree).
  void locate(const Json& node, const SourceLocation& where);

 private:
  friend class LocatingParser;
  Json root_;
  std::string name_;
  std::filesystem::path base_dir_;
  std::unordered_map<const Json*, SourceLocation> locations_;
};

// A value in a document: what plugins' parameters are read from.
struct Node {
  const Json* json = nullptr;
  const Document* document = nullptr;

  SourceLocation location() const { return document ? document->location(*json) : SourceLocation{}; }
  [[noreturn]] void fail(const std::string& message) const { throw SceneError(location(), message); }
  const Node member(const std::string& key) const;  // json null node when absent
  bool has(const std::string& key) const { return json->is_object() && json->contains(key); }
};

}  // namespace glint
