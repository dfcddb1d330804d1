#include "glint/contract/document.h"
#include "glint/contract/files.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

namespace glint {

// Builds the JSON tree from SAX events while recording the line of every value. nlohmann's lexer
// reads through an input iterator we own, so the offset of the last character read is known at
// each event; offsets become lines through a table of line starts.
class LocatingParser : public nlohmann::json_sax<Json> {
 public:
  LocatingParser(Document& doc, const std::string& text) : doc_(doc), text_(text) {
    line_starts_.push_back(0);
    for (size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') line_starts_.push_back(i + 1);
  }

  struct Iterator {
    using iterator_category = std::input_iterator_tag;
    using value_type = char;
    using difference_type = std::ptrdiff_t;
    using pointer = const char*;
    using reference = const char&;
    const char* p;
    size_t* consumed;
    const char& operator*() const { return *p; }
    Iterator& operator++() {
      ++p;
      ++*consumed;
      return *this;
    }
    Iterator operator++(int) {
      Iterator old = *this;
      ++*this;
      return old;
    }
    bool operator==(const Iterator& o) const { return p == o.p; }
    bool operator!=(const Iterator& o) const { return p != o.p; }
  };

  void parse() {
    Iterator begin{text_.data(), &consumed_}, end{text_.data() + text_.size(), &consumed_};
    // JSON with comments (// and /* */), as VS Code and many tools read it.
    Json::sax_parse(begin, end, this, nlohmann::json::input_format_t::json, true, /*ignore_comments=*/true);
    if (error_) throw *error_;
  }

  int line_at(size_t offset) const {
    const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
    return static_cast<int>(it - line_starts_.begin());
  }

  // The line of the token just read: the last non-space character consumed (a number's lexer
  // reads one character past its end).
  int token_line() const {
    size_t i = std::min(consumed_, text_.size());
    while (i > 0 && std::isspace(static_cast<unsigned char>(text_[i - 1]))) --i;
    if (i > 0 && std::strchr(",]}", text_[i - 1]) && last_was_number_) --i;
    while (i > 0 && std::isspace(static_cast<unsigned char>(text_[i - 1]))) --i;
    return line_at(i > 0 ? i - 1 : 0);
  }

  bool null() override { return value(Json(nullptr)); }
  bool boolean(bool v) override { return value(Json(v)); }
  bool number_integer(number_integer_t v) override { return number(Json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return number(Json(v)); }
  bool number_float(number_float_t v, const string_t&) override { return number(Json(v)); }
  bool string(string_t& v) override { return value(Json(v)); }
  bool binary(binary_t&) override { return value(Json(nullptr)); }

  bool start_object(std::size_t) override { return open(Json::object()); }
  bool start_array(std::size_t) override { return open(Json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

  bool key(string_t& k) override {
    stack_.back().key = k;
    stack_.back().key_line = token_line();
    if (stack_.back().node->contains(k)) {
      error_ = SceneError(where(token_line()), "duplicate key \"" + k + "\"");
      return false;
    }
    return true;
  }

  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) override {
    // nlohmann's text is "[json.exception.parse_error.101] parse error at line 3, column 5:
    // syntax error while parsing value - ..."; keep what comes after its own position.
    std::string message = ex.what();
    if (const auto bracket = message.find("] "); bracket != std::string::npos) message = message.substr(bracket + 2);
    if (const auto column = message.find(", column "); column != std::string::npos)
      if (const auto colon = message.find(": ", column); colon != std::string::npos) message = message.substr(colon + 2);
    size_t at = position > 0 ? position - 1 : 0;
    // A comment left open is reported at the end of the file; the line it opens on says more.
    if (message.find("missing closing '*/'") != std::string::npos)
      if (const auto open = text_.rfind("/*", at); open != std::string::npos) at = open;
    error_ = SceneError(where(line_at(at)), "JSON syntax error: " + message);
    return false;
  }

 private:
  struct Frame {
    Json* node;
    std::string key;
    int key_line = 0;
    std::vector<int> element_lines;  // arrays: lines assigned once the array stops growing
    int line = 0;
  };

  SourceLocation where(int line) const { return {doc_.name_, line}; }

  bool number(Json v) {
    last_was_number_ = true;
    const bool ok = value(std::move(v));
    last_was_number_ = false;
    return ok;
  }

  Json* insert(Json v, int line) {
    if (stack_.empty()) {
      doc_.root_ = std::move(v);
      root_line_ = line;
      return &doc_.root_;
    }
    Frame& f = stack_.back();
    if (f.node->is_object()) {
      Json& slot = (*f.node)[f.key];
      slot = std::move(v);
      doc_.locations_[&slot] = where(f.key_line);
      return &slot;
    }
    f.node->push_back(std::move(v));
    f.element_lines.push_back(line);
    return &f.node->back();
  }

  bool value(Json v) {
    insert(std::move(v), token_line());
    return true;
  }

  bool open(Json v) {
    const int line = token_line();
    if (stack_.size() >= kMaxJsonDepth) {
      error_ = SceneError(where(line), "arrays and objects are nested more than " + std::to_string(kMaxJsonDepth) +
                                           " deep");
      return false;
    }
    Json* node = insert(std::move(v), line);
    stack_.push_back({node, {}, 0, {}, line});
    return true;
  }

  bool close() {
    Frame f = std::move(stack_.back());
    stack_.pop_back();
    if (f.node->is_array())
      for (size_t i = 0; i < f.element_lines.size(); ++i)
        doc_.locations_[&(*f.node)[i]] = where(f.element_lines[i]);
    if (stack_.empty()) doc_.locations_[&doc_.root_] = where(root_line_);
    return true;
  }

  Document& doc_;
  const std::string& text_;
  std::vector<size_t> line_starts_;
  size_t consumed_ = 0;
  bool last_was_number_ = false;
  int root_line_ = 1;
  std::vector<Frame> stack_;
  std::optional<SceneError> error_;
};

std::shared_ptr<Document> Document::parse_string(const std::string& text, const std::string& name,
                                                 const std::filesystem::path& base_dir) {
  auto doc = std::make_shared<Document>();
  doc->name_ = name;
  doc->base_dir_ = base_dir;
  LocatingParser parser(*doc, text);
  parser.parse();
  if (!doc->root_.is_object())
    throw SceneError({name, 1}, "a scene file must hold one JSON object");
  return doc;
}

std::shared_ptr<Document> Document::from_json(Json root, const std::string& name,
                                              const std::filesystem::path& base_dir) {
  auto doc = std::make_shared<Document>();
  doc->name_ = name;
  doc->base_dir_ = base_dir;
  doc->root_ = std::move(root);
  if (!doc->root_.is_object()) throw SceneError({name, 0}, "a scene must be one JSON object");
  return doc;
}

size_t nesting_depth(const Json& value) {
  size_t deepest = 0;
  std::vector<std::pair<const Json*, size_t>> todo{{&value, 0}};
  while (!todo.empty()) {
    const auto [n, depth] = todo.back();
    todo.pop_back();
    if (!n->is_structured()) continue;
    deepest = std::max(deepest, depth + 1);
    for (const auto& child : *n) todo.push_back({&child, depth + 1});
  }
  return deepest;
}

void Document::locate(const Json& node, const SourceLocation& where) {
  std::vector<const Json*> todo{&node};
  while (!todo.empty()) {
    const Json* n = todo.back();
    todo.pop_back();
    locations_[n] = where;
    if (n->is_structured())
      for (const auto& child : *n) todo.push_back(&child);
  }
}

std::shared_ptr<Document> Document::parse_file(const std::filesystem::path& path) {
  std::string text;
  try {
    text = read_whole_file(path, kMaxSceneTextBytes);
  } catch (const FileError& e) {
    throw SceneError({path.string(), 0}, e.reason());
  }
  return parse_string(text, path.string(), path.parent_path());
}

SourceLocation Document::location(const Json& node) const {
  const auto it = locations_.find(&node);
  return it != locations_.end() ? it->second : SourceLocation{name_, 0};
}

void Document::apply_override(const std::string& assignment) {
  // Located at the assignment, cut short: every value it holds keeps a copy of the location.
  const SourceLocation where{"--set " + (assignment.size() > 80 ? assignment.substr(0, 77) + "..." : assignment), 0};
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw SceneError(where, "expected KEY=VALUE");
  const std::string path = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  Json value = Json::parse(text, nullptr, false);
  if (value.is_discarded()) value = text;  // a bare word is a string
  if (nesting_depth(value) > kMaxJsonDepth)
    throw SceneError(where, "arrays and objects are nested more than " + std::to_string(kMaxJsonDepth) + " deep");

  Json* node = &root_;
  std::stringstream keys(path);
  std::string key;
  std::vector<std::string> parts;
  while (std::getline(keys, key, '.')) parts.push_back(key);
  for (size_t i = 0; i < parts.size(); ++i) {
    const std::string& k = parts[i];
    if (node->is_array()) {
      char* end = nullptr;
      const long index = std::strtol(k.c_str(), &end, 10);
      if (*end || index < 0 || static_cast<size_t>(index) >= node->size())
        throw SceneError(where, "\"" + k + "\" is not an index of the array at \"" + path + "\"");
      node = &(*node)[static_cast<size_t>(index)];
    } else {
      if (!node->is_object()) throw SceneError(where, "\"" + path + "\" does not name an object member");
      node = &(*node)[k];
    }
    if (i + 1 < parts.size() && node->is_null()) *node = Json::object();
  }
  *node = std::move(value);
  locate(*node, where);  // the new node and any it holds are located at the command line
}

const Node Node::member(const std::string& key) const {
  static const Json null_json;
  if (!json->is_object()) return {&null_json, nullptr};
  const auto it = json->find(key);
  if (it == json->end()) return {&null_json, nullptr};
  return {&*it, document};
}

}  // namespace glint
