// The folders where glint keeps files it derived (converted textures, synthesized ones) between
// runs, and the seal that lets a later run trust an entry: a file planted or cut short in the
// cache is made again, never used.
#pragma once

#include <filesystem>
#include <string>

namespace glint {

// $<env_variable>, else $XDG_CACHE_HOME/glint/<kind>, else ~/.cache/glint/<kind>, else a folder
// of this user's own in the temporary folder. Created private (0700); throws std::runtime_error
// when the folder belongs to another user or others may write to it.
std::filesystem::path file_cache_folder(const char* env_variable, const std::string& kind);

// True when entry exists and its seal (a file beside it) records this key and the hash of the
// entry's bytes as they are now.
bool cache_entry_sealed(const std::filesystem::path& entry, const std::string& key);
// Records key and the entry's hash beside it, atomically.
void seal_cache_entry(const std::filesystem::path& entry, const std::string& key);

}  // namespace glint
