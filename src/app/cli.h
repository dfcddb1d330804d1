// What the subcommands share: argument parsing helpers and the plugin registry set-up.
#pragma once

#include "glint/contract/plugin.h"

#include <optional>
#include <string>
#include <vector>

namespace glint::cli {

// Exit statuses: 0 everything worked, 1 bad command line, 2 a scene or image failed.
inline constexpr int kExitOk = 0, kExitUsage = 1, kExitFailed = 2;

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Walks argv: flags with values, repeated flags, and positional arguments.
class Args {
 public:
  Args(int argc, char** argv, int first);
  bool flag(const std::string& name);                              // --name
  std::optional<std::string> value(const std::string& name, const std::string& alias = "");
  std::vector<std::string> values(const std::string& name);        // repeated --name V
  std::vector<std::string> positional();  // what remains; an unknown --flag is a UsageError

 private:
  std::vector<std::string> args_;
};

int parse_int(const std::string& flag, const std::string& text, long lo, long hi);

// printf into a string, for log lines.
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

// A message as a terminal may show it: control characters (terminal escapes) written as \xNN,
// and a line of over 1000 characters cut in the middle, saying how much was left out.
std::string printable(const std::string& message);
// What an exception says, in words a user can act on: std::bad_alloc alone says nothing.
std::string describe(const std::exception& e);

// The registry with every plugin of the search path loaded.
Registry& registry(const std::vector<std::string>& plugin_paths);

int render(int argc, char** argv);
int info(int argc, char** argv);
int compare(int argc, char** argv);
int plugins(int argc, char** argv);
int merge(int argc, char** argv);
int farm(int argc, char** argv);
int synth(int argc, char** argv);
int maketx(int argc, char** argv);
int convert(int argc, char** argv);
int version();
std::string version_string();  // "0.1.0 (git abcdef012345)", for the metadata outputs carry

}  // namespace glint::cli
