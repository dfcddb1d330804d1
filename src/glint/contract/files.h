// Files a scene names and files glint writes, handled as hostile input (docs/file_safety.md):
// read only regular files within a size limit and from the folders the scene may read; write
// through an exclusive temporary, checking every byte, then rename into place.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

// Scene texts (JSON, .pov and their includes) and data files (meshes, glTF buffers).
inline constexpr std::uintmax_t kMaxSceneTextBytes = std::uintmax_t(256) << 20;
inline constexpr std::uintmax_t kMaxDataFileBytes = std::uintmax_t(4) << 30;

// A file that cannot be read or written: what() is "cannot read PATH: REASON", reason() the end.
class FileError : public std::runtime_error {
 public:
  FileError(const std::string& verb, const std::filesystem::path& path, const std::string& reason)
      : std::runtime_error("cannot " + verb + " " + path.string() + ": " + reason), reason_(reason) {}
  const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
};

// Why a path as written cannot name a file (a NUL or control character), or "" when it can.
std::string path_text_problem(std::string_view text);

// The whole of a regular file. Refuses FIFOs, devices and folders by their type (never blocking
// on them) and files over max_bytes, with a message that names the file and the limit.
std::string read_whole_file(const std::filesystem::path& path, std::uintmax_t max_bytes);

// The folders a scene's files may come from. While a ReadScope is alive, every path a scene
// names must resolve (symbolic links followed) inside one of its roots: the front end gives the
// scene's own folder, the folders the user allowed (`--allow-path`, GLINT_ALLOW_PATH) and its
// own (POV-Ray's include folders). Without a scope every path is allowed (plugins used alone).
class ReadScope {
 public:
  explicit ReadScope(std::vector<std::filesystem::path> roots);
  ~ReadScope();
  ReadScope(const ReadScope&) = delete;
  ReadScope& operator=(const ReadScope&) = delete;

 private:
  std::vector<std::filesystem::path> saved_;
  bool had_scope_;
};
// Why the current scope refuses path, or "" when it may be read.
std::string read_scope_problem(const std::filesystem::path& path);

// Writes bytes to path so that a reader sees the old file or the whole new one: an exclusive,
// unpredictable temporary in the same folder (never following a link planted there), every
// write and the flush to disk checked, then a rename. Throws std::runtime_error naming path.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);
// Every byte to fd, retried on EINTR; throws std::runtime_error naming `target` (a full disk).
void write_all(int fd, std::string_view bytes, const std::filesystem::path& target);

// A temporary beside path, created exclusively and removed if the process is interrupted
// (SIGINT, SIGTERM) before commit() renames it into place; removed on destruction otherwise.
// For writers that need a file name (libraries that write files themselves).
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::filesystem::path& target);
  ~TemporaryFile();
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  const std::filesystem::path& path() const { return temp_; }
  int fd() const { return fd_; }
  // Flushes to disk and renames over the target; throws std::runtime_error naming the target.
  void commit();

 private:
  std::filesystem::path target_, temp_;
  int fd_ = -1;
  int slot_ = -1;
};

// Installs the handlers that remove pending temporaries on SIGINT/SIGTERM (then exit as the
// signal would), and ignores SIGXFSZ so that a file-size limit is an error, not a kill.
void install_temporary_cleanup();

}  // namespace glint
