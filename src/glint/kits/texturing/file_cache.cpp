#include "glint/kits/texturing/file_cache.h"

#include "glint/contract/files.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace glint {
namespace fs = std::filesystem;
namespace {

// FNV-1a, 64 bits: the same on every platform (std::hash is not).
std::string content_hash(const std::string& bytes) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ULL;
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

fs::path seal_of(const fs::path& entry) { return entry.parent_path() / (entry.filename().string() + ".seal"); }

void make_private_folder(const fs::path& folder) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw std::runtime_error("cannot create the cache folder " + folder.string() + ": " + ec.message());
  struct stat st {};
  if (lstat(folder.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw std::runtime_error("the cache folder " + folder.string() + " is not a folder");
  if (st.st_uid != geteuid())
    throw std::runtime_error("the cache folder " + folder.string() + " belongs to another user; glint will not "
                             "trust files in it");
  if (st.st_mode & S_IWOTH)
    throw std::runtime_error("the cache folder " + folder.string() + " may be written by any user; glint will not "
                             "trust files in it");
}

}  // namespace

fs::path file_cache_folder(const char* env_variable, const std::string& kind) {
  fs::path folder;
  if (const char* dir = std::getenv(env_variable); dir && *dir) folder = dir;
  else if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) folder = fs::path(xdg) / "glint" / kind;
  else if (const char* home = std::getenv("HOME"); home && *home) folder = fs::path(home) / ".cache" / "glint" / kind;
  else {
    // The shared temporary folder: a folder of this user's own, made private before use.
    const fs::path mine = fs::temp_directory_path() / ("glint-cache-" + std::to_string(geteuid()));
    std::error_code ec;
    fs::create_directory(mine, ec);
    ::chmod(mine.c_str(), 0700);
    make_private_folder(mine);
    folder = mine / kind;
  }
  make_private_folder(folder);
  return folder;
}

bool cache_entry_sealed(const fs::path& entry, const std::string& key) {
  try {
    const std::string seal = read_whole_file(seal_of(entry), 1 << 16);
    return seal == key + "\n" + content_hash(read_whole_file(entry, kMaxDataFileBytes)) + "\n";
  } catch (const std::exception&) {
    return false;
  }
}

void seal_cache_entry(const fs::path& entry, const std::string& key) {
  write_file_atomically(seal_of(entry), key + "\n" + content_hash(read_whole_file(entry, kMaxDataFileBytes)) + "\n");
}

}  // namespace glint
