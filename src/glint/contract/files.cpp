#include "glint/contract/files.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace glint {
namespace fs = std::filesystem;

namespace {

std::string error_text(int err) { return std::strerror(err); }

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string mib(std::uintmax_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

}  // namespace

std::string path_text_problem(std::string_view text) {
  for (unsigned char c : text) {
    if (c == 0) return "the path holds a NUL byte";
    if (c < 0x20 || c == 0x7f) return "the path holds a control character";
  }
  return "";
}

std::string read_whole_file(const fs::path& path, std::uintmax_t max_bytes) {
  if (const std::string problem = path_text_problem(path.native()); !problem.empty())
    throw FileError("read", "a file", problem);
  // O_NONBLOCK: opening a FIFO for reading must not wait for a writer; the type check follows.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    const int err = errno;
    throw FileError("read", path, err == ENOENT ? "no such file" : error_text(err));
  }
  struct stat st {};
  std::string bytes;
  try {
    if (fstat(fd, &st) != 0) throw FileError("read", path, error_text(errno));
    if (!S_ISREG(st.st_mode)) throw FileError("read", path, kind_of(st.st_mode));
    if (std::uintmax_t(st.st_size) > max_bytes)
      throw FileError("read", path, mib(std::uintmax_t(st.st_size)) + ", more than the " + mib(max_bytes) +
                                        " glint reads from such a file");
    bytes.resize(size_t(st.st_size));
    size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) throw FileError("read", path, error_text(errno));
      if (n == 0) break;  // the file shrank while being read
      done += size_t(n);
    }
    bytes.resize(done);
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
  return bytes;
}

// ---- Read scope ------------------------------------------------------------------------------

namespace {

std::mutex scope_mutex;
std::vector<fs::path> scope_roots;  // guarded by scope_mutex
bool scope_active = false;

fs::path resolved(const fs::path& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p).lexically_normal() : r;
}

bool inside(const fs::path& path, const fs::path& root) {
  auto r = root.begin(), p = path.begin();
  for (; r != root.end(); ++r, ++p) {
    if (r->empty()) continue;  // the trailing separator of "dir/"
    if (p == path.end() || *p != *r) return false;
  }
  return true;
}

}  // namespace

ReadScope::ReadScope(std::vector<fs::path> roots) {
  std::lock_guard lock(scope_mutex);
  saved_ = scope_roots;
  had_scope_ = scope_active;
  scope_roots.clear();
  for (const auto& r : roots) scope_roots.push_back(resolved(r));
  scope_active = true;
}

ReadScope::~ReadScope() {
  std::lock_guard lock(scope_mutex);
  scope_roots = saved_;
  scope_active = had_scope_;
}

std::string read_scope_problem(const fs::path& path) {
  if (const std::string problem = path_text_problem(path.native()); !problem.empty()) return problem;
  std::lock_guard lock(scope_mutex);
  if (!scope_active) return "";
  const fs::path p = resolved(path);
  for (const auto& root : scope_roots)
    if (inside(p, root)) return "";
  std::string roots;
  for (const auto& root : scope_roots) roots += (roots.empty() ? "" : ", ") + root.string();
  return p.string() + " lies outside the folders the scene may read (" + roots +
         "); --allow-path DIR allows another";
}

// ---- Temporaries and atomic writes -----------------------------------------------------------

namespace {

// Pending temporaries, for the signal handler: plain arrays, since a handler may only unlink.
constexpr int kSlots = 64;
std::array<std::array<char, PATH_MAX>, kSlots> slot_paths;
std::array<size_t, kSlots> slot_extension_lengths;
std::array<std::atomic<int>, kSlots> slot_state{};  // 0 free, 1 being filled, 2 pending

int claim_slot(const fs::path& p, size_t extension_length) {
  if (p.native().size() >= PATH_MAX) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (slot_state[size_t(i)].compare_exchange_strong(expected, 1)) {
      std::memcpy(slot_paths[size_t(i)].data(), p.c_str(), p.native().size() + 1);
      slot_extension_lengths[size_t(i)] = extension_length;
      slot_state[size_t(i)].store(2);
      return i;
    }
  }
  return -1;  // more than kSlots writes at once: this one is not cleaned on a signal
}

void release_slot(int slot) {
  if (slot >= 0) slot_state[size_t(slot)].store(0);
}

// Removes a temporary and its companions: a library given the temporary's name may write a file
// of its own beside it, named after it (OpenImageIO's maketx writes NAME.<hex>.temp.tx and renames
// it onto NAME.tx). The temporary's stem (its name less the target's extension) ends in a random
// number, so every file in its folder whose name is that stem and a dot is this process's. Only
// system calls and string functions on fixed buffers: this runs in a signal handler.
void remove_with_companions(const char* path, size_t extension_length) {
  ::unlink(path);
  const char* slash = std::strrchr(path, '/');
  const char* name = slash ? slash + 1 : path;
  const size_t length = std::strlen(name);
  if (extension_length >= length) return;
  const size_t stem = length - extension_length;
  char dir[PATH_MAX] = ".";
  if (slash) {
    const size_t n = slash == path ? 1 : size_t(slash - path);  // "/x": the root
    std::memcpy(dir, path, n);
    dir[n] = 0;
  }
  const int fd = ::open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  alignas(dirent64) char entries[4096];
  for (ssize_t n; (n = getdents64(fd, entries, sizeof entries)) > 0;)
    for (ssize_t at = 0; at < n;) {
      const auto* entry = reinterpret_cast<const dirent64*>(entries + at);
      at += entry->d_reclen;
      if (std::strncmp(entry->d_name, name, stem) == 0 && entry->d_name[stem] == '.') ::unlinkat(fd, entry->d_name, 0);
    }
  ::close(fd);
}

void remove_pending_and_reraise(int sig) {
  for (int i = 0; i < kSlots; ++i)
    if (slot_state[size_t(i)].load() == 2)
      remove_with_companions(slot_paths[size_t(i)].data(), slot_extension_lengths[size_t(i)]);
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

std::string random_hex() {
  unsigned char bytes[8];
  if (getrandom(bytes, sizeof bytes, 0) != ssize_t(sizeof bytes)) {
    static std::atomic<unsigned long long> counter{0};
    const unsigned long long v = (unsigned long long)(std::rand()) << 20 ^ counter++;
    std::memcpy(bytes, &v, sizeof bytes);
  }
  char text[17];
  for (int i = 0; i < 8; ++i) std::snprintf(text + 2 * i, 3, "%02x", bytes[i]);
  return text;
}

// ".name.tmp-PID-": the process id lets a later run tell a dead writer's leftovers.
std::string temporary_prefix(const fs::path& target) {
  std::string prefix = ".";  // appended, not operator+: GCC 12 warns falsely (-Wrestrict) on that
  prefix += target.stem().string();
  prefix += ".tmp-";
  return prefix;
}

void remove_stale_temporaries(const fs::path& dir, const fs::path& target) {
  const std::string prefix = temporary_prefix(target);
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0 || entry.path().extension() != target.extension()) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid > 0 && kill(pid_t(pid), 0) != 0 && errno == ESRCH) fs::remove(entry.path(), ec);
  }
}

}  // namespace

void install_temporary_cleanup() {
  struct sigaction sa {};
  sa.sa_handler = remove_pending_and_reraise;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
  ::signal(SIGXFSZ, SIG_IGN);
}

TemporaryFile::TemporaryFile(const fs::path& target) : target_(target) {
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw std::runtime_error("cannot write " + target.string() + ": folder " + dir.string() + " does not exist");
  if (const std::string problem = path_text_problem(target.native()); !problem.empty())
    throw std::runtime_error("cannot write a file: " + problem);
  remove_stale_temporaries(dir, target);
  for (int attempt = 0; attempt < 16 && fd_ < 0; ++attempt) {
    temp_ = dir / (temporary_prefix(target) + std::to_string(getpid()) + "-" + random_hex() +
                   target.extension().string());
    // Registered before it exists: a signal between the two must still find it.
    slot_ = claim_slot(temp_, target.extension().native().size());
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd_ >= 0) break;
    const int err = errno;
    release_slot(slot_);
    slot_ = -1;
    if (err != EEXIST) {
      temp_.clear();
      throw std::runtime_error("cannot write " + target.string() + ": " + error_text(err));
    }
  }
  if (fd_ < 0) {
    temp_.clear();
    throw std::runtime_error("cannot write " + target.string() + ": no free temporary name");
  }
}

TemporaryFile::~TemporaryFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!temp_.empty()) remove_with_companions(temp_.c_str(), target_.extension().native().size());
  release_slot(slot_);
}

void TemporaryFile::commit() {
  const auto fail = [&](int err) { throw std::runtime_error("cannot write " + target_.string() + ": " + error_text(err)); };
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail(errno);
  // Reopened by name: a library may have written through its own handle, or replaced the file
  // by a rename of its own; what is flushed and renamed is what the name holds now, never a link.
  const int now = ::open(temp_.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (now < 0) fail(errno);
  const bool synced = ::fsync(now) == 0 || errno == EINVAL;  // EINVAL: a file system without fsync
  const int sync_err = errno;
  ::close(now);
  if (!synced) fail(sync_err);
  if (::rename(temp_.c_str(), target_.c_str()) != 0) fail(errno);
  temp_.clear();
  release_slot(slot_);
  slot_ = -1;
}

void write_all(int fd, std::string_view bytes, const fs::path& target) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("cannot write " + target.string() + ": " + error_text(n < 0 ? errno : EIO));
    done += size_t(n);
  }
}

void write_file_atomically(const fs::path& path, std::string_view bytes) {
  TemporaryFile tmp(path);
  write_all(tmp.fd(), bytes, path);
  tmp.commit();
}

}  // namespace glint
