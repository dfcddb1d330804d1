#include "log.h"

#include "cli.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <mutex>

namespace glint::cli {
namespace {

struct LogState {
  LogLevel level = LogLevel::Normal;
  int file = -1;
  std::string path;
  bool failed = false;
  std::mutex mutex;
};
LogState& state() {
  static LogState s;
  return s;
}

// Appending, never following a link planted at the name, refusing what is not a plain file (a
// FIFO would block the render); O_APPEND makes each line one write, so workers may share a log.
int open_log_file(const std::string& path) {
  if (path.empty()) throw UsageError("--log-file needs a file name");
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644);
  if (fd < 0 && errno == ELOOP)
    throw UsageError("cannot open the log file " + printable(path) + ": it is a symbolic link (not followed)");
  if (fd < 0 && errno == ENXIO) throw UsageError("the log file " + printable(path) + " is not a regular file");
  if (fd < 0) throw UsageError("cannot open the log file " + printable(path) + ": " + std::strerror(errno));
  struct stat st {};
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw UsageError("the log file " + printable(path) + " is not a regular file");
  }
  fcntl(fd, F_SETFL, O_APPEND);
  return fd;
}

void write_file_line(LogState& s, const std::string& line) {
  if (s.file < 0) return;
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ ", &utc);
  std::string text;  // every line of a message stamped, so that a log greps by time
  for (size_t start = 0; start <= line.size();) {
    const size_t end = std::min(line.find('\n', start), line.size());
    text += stamp + line.substr(start, end - start) + "\n";
    start = end + 1;
  }
  if (::write(s.file, text.data(), text.size()) != ssize_t(text.size()) && !s.failed) {
    s.failed = true;  // said once; the render goes on
    std::fprintf(stderr, "glint: warning: cannot write to the log file %s (%s); logging there stopped\n",
                 printable(s.path).c_str(), std::strerror(errno));
    ::close(s.file);
    s.file = -1;
  }
}

void emit(LogLevel needs, const std::string& line) {
  LogState& s = state();
  if (s.level < needs) return;
  std::lock_guard lock(s.mutex);
  std::fprintf(stderr, "%s\n", line.c_str());
  std::fflush(stderr);
  write_file_line(s, line);
}

}  // namespace

void configure_log(int& argc, char** argv) {
  LogState& s = state();
  int kept = 2;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-q" || a == "--quiet") {
      s.level = LogLevel::Quiet;
    } else if (a == "-v" || a == "--verbose") {
      s.level = LogLevel::Verbose;
    } else if (a == "--log-file") {
      if (i + 1 >= argc) throw UsageError("--log-file needs a file name");
      s.path = argv[++i];
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  if (!s.path.empty()) s.file = open_log_file(s.path);
}

LogLevel log_level() { return state().level; }
void log_error(const std::string& line) { emit(LogLevel::Quiet, line); }
void log_warning(const std::string& line) { emit(LogLevel::Quiet, line); }
void log_info(const std::string& line) { emit(LogLevel::Normal, line); }
void log_detail(const std::string& line) { emit(LogLevel::Verbose, line); }
bool log_file_open() { return state().file >= 0; }
void log_file_only(const std::string& line) {
  LogState& s = state();
  std::lock_guard lock(s.mutex);
  write_file_line(s, line);
}

}  // namespace glint::cli
