#include "cli.h"

#include <charconv>
#include <cstdarg>
#include <cstdio>
#include <new>

namespace glint::cli {

std::string format(const char* fmt, ...) {
  va_list args, again;
  va_start(args, fmt);
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, fmt, args);
  va_end(args);
  std::string out(size_t(std::max(n, 0)), '\0');
  std::vsnprintf(out.data(), out.size() + 1, fmt, again);
  va_end(again);
  return out;
}

Args::Args(int argc, char** argv, int first) : args_(argv + first, argv + argc) {}

bool Args::flag(const std::string& name) {
  const auto it = std::find(args_.begin(), args_.end(), name);
  if (it == args_.end()) return false;
  args_.erase(it);
  return true;
}

std::optional<std::string> Args::value(const std::string& name, const std::string& alias) {
  std::optional<std::string> out;
  for (size_t i = 0; i < args_.size();) {
    if (args_[i] == name || (!alias.empty() && args_[i] == alias)) {
      if (i + 1 >= args_.size()) throw UsageError(args_[i] + " needs a value");
      out = args_[i + 1];
      args_.erase(args_.begin() + long(i), args_.begin() + long(i) + 2);
    } else if (args_[i].rfind(name + "=", 0) == 0) {
      out = args_[i].substr(name.size() + 1);
      args_.erase(args_.begin() + long(i));
    } else {
      ++i;
    }
  }
  return out;
}

std::vector<std::string> Args::values(const std::string& name) {
  std::vector<std::string> out;
  for (size_t i = 0; i < args_.size();) {
    if (args_[i] == name) {
      if (i + 1 >= args_.size()) throw UsageError(name + " needs a value");
      out.push_back(args_[i + 1]);
      args_.erase(args_.begin() + long(i), args_.begin() + long(i) + 2);
    } else if (args_[i].rfind(name + "=", 0) == 0) {
      out.push_back(args_[i].substr(name.size() + 1));
      args_.erase(args_.begin() + long(i));
    } else {
      ++i;
    }
  }
  return out;
}

std::vector<std::string> Args::positional() {
  for (const auto& a : args_)
    if (a.size() > 1 && a[0] == '-') throw UsageError("unknown option " + a);
  return args_;
}

std::string printable(const std::string& message) {
  // A long line keeps its head and its tail (where a message's list of known names goes).
  constexpr size_t kHead = 700, kTail = 300;
  std::string out;
  for (size_t start = 0; start <= message.size();) {
    size_t end = message.find('\n', start);
    if (end == std::string::npos) end = message.size();
    std::string line = message.substr(start, end - start);
    if (line.size() > kHead + kTail)
      line = line.substr(0, kHead) + "... (" + std::to_string(line.size() - kHead - kTail) + " characters left out) ..." +
             line.substr(line.size() - kTail);
    for (unsigned char c : line) {
      if (c < 0x20 || c == 0x7f) {
        char escaped[8];
        std::snprintf(escaped, sizeof escaped, "\\x%02x", c);
        out += escaped;
      } else {
        out += char(c);
      }
    }
    if (end == message.size()) break;
    out += '\n';
    start = end + 1;
  }
  return out;
}

std::string describe(const std::exception& e) {
  if (dynamic_cast<const std::bad_alloc*>(&e))
    return "out of memory: the input asks for more memory than this machine has (an absurd size or count?)";
  return e.what();
}

int parse_int(const std::string& flag, const std::string& text, long lo, long hi) {
  long v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || v < lo || v > hi)
    throw UsageError(flag + " needs an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                     "], not \"" + text + "\"");
  return int(v);
}

Registry& registry(const std::vector<std::string>& plugin_paths) {
  static Registry r;
  static bool loaded = false;
  if (!loaded) {
    r.load_directories(plugin_search_path(plugin_paths));
    loaded = true;
  }
  return r;
}

}  // namespace glint::cli
