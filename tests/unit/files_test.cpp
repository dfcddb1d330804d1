// Files as hostile input: reads by type and size, the read scope, atomic and checked writes,
// temporaries removed on signals, and the cache's seal.
#include "glint/contract/files.h"
#include "glint/kits/texturing/file_cache.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

namespace glint {
namespace {
namespace fs = std::filesystem;

class FilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/glint-files-XXXXXX";
    dir_ = mkdtemp(tmpl);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void put(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
  std::string message_of(const std::function<void()>& f) {
    try {
      f();
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(FilesTest, ReadsARegularFileWhole) {
  put(dir_ / "a.txt", std::string("one\0two", 7));
  EXPECT_EQ(read_whole_file(dir_ / "a.txt", 100), std::string("one\0two", 7));
}

TEST_F(FilesTest, RefusesFifosDevicesAndFoldersByTypeWithoutBlocking) {
  ASSERT_EQ(mkfifo((dir_ / "pipe").c_str(), 0600), 0);
  // No writer ever opens the FIFO: a read that waited for one would hang the test.
  EXPECT_EQ(message_of([&] { read_whole_file(dir_ / "pipe", 100); }), "cannot read " + (dir_ / "pipe").string() + ": a FIFO");
  EXPECT_EQ(message_of([&] { read_whole_file("/dev/zero", 100); }), "cannot read /dev/zero: a device");
  EXPECT_EQ(message_of([&] { read_whole_file(dir_, 100); }), "cannot read " + dir_.string() + ": a folder");
  EXPECT_EQ(message_of([&] { read_whole_file(dir_ / "none", 100); }), "cannot read " + (dir_ / "none").string() + ": no such file");
}

TEST_F(FilesTest, RefusesFilesOverTheLimitBeforeReadingThem) {
  const fs::path big = dir_ / "big";
  { std::ofstream(big) << "x"; }
  fs::resize_file(big, std::uintmax_t(3) << 20);  // sparse: nothing is allocated
  EXPECT_EQ(message_of([&] { read_whole_file(big, std::uintmax_t(2) << 20); }),
            "cannot read " + big.string() + ": 3 MiB, more than the 2 MiB glint reads from such a file");
}

TEST_F(FilesTest, PathsWithNulOrControlCharactersNameNoFile) {
  EXPECT_EQ(path_text_problem("a/b.png"), "");
  EXPECT_EQ(path_text_problem(std::string("a\0b", 3)), "the path holds a NUL byte");
  EXPECT_EQ(path_text_problem("a\x1b[31mb"), "the path holds a control character");
  EXPECT_EQ(path_text_problem("caf\xc3\xa9.png"), "");  // UTF-8 is fine
  put(dir_ / "a", "x");
  EXPECT_EQ(message_of([&] { read_whole_file(std::string((dir_ / "a").string() + std::string("\0b", 2)), 10); }),
            "cannot read a file: the path holds a NUL byte");
}

TEST_F(FilesTest, AScopeAllowsItsFolderTreeOnly) {
  fs::create_directories(dir_ / "scene" / "textures");
  fs::create_directories(dir_ / "elsewhere");
  put(dir_ / "elsewhere" / "secret", "x");
  fs::create_symlink(dir_ / "elsewhere" / "secret", dir_ / "scene" / "link");
  EXPECT_EQ(read_scope_problem("/etc/passwd"), "") << "no scope: everything";
  {
    ReadScope scope({dir_ / "scene"});
    EXPECT_EQ(read_scope_problem(dir_ / "scene" / "textures" / "a.png"), "");
    EXPECT_EQ(read_scope_problem(dir_ / "scene" / "textures" / ".." / "a.png"), "");
    EXPECT_NE(read_scope_problem(dir_ / "scene" / ".." / "elsewhere" / "secret"), "");
    EXPECT_NE(read_scope_problem("/etc/passwd"), "");
    EXPECT_NE(read_scope_problem(dir_ / "scene" / "link"), "") << "a link out of the tree is followed, then refused";
    EXPECT_NE(read_scope_problem(dir_ / "scenery"), "") << "a prefix of the name is not the folder";
    EXPECT_EQ(read_scope_problem(dir_ / "scene" / "link"),
              (dir_ / "elsewhere" / "secret").string() + " lies outside the folders the scene may read (" +
                  (dir_ / "scene").string() + "); --allow-path DIR allows another");
    {
      ReadScope wider({dir_ / "scene", dir_ / "elsewhere"});
      EXPECT_EQ(read_scope_problem(dir_ / "scene" / "link"), "");
    }
    EXPECT_NE(read_scope_problem(dir_ / "elsewhere" / "secret"), "") << "the outer scope is back";
  }
  EXPECT_EQ(read_scope_problem("/etc/passwd"), "");
}

TEST_F(FilesTest, AtomicWriteReplacesALinkPlantedAtTheTargetNotItsTarget) {
  put(dir_ / "victim", "keep");
  fs::create_symlink(dir_ / "victim", dir_ / "out.png");
  write_file_atomically(dir_ / "out.png", "image");
  EXPECT_EQ(read_whole_file(dir_ / "victim", 100), "keep");
  EXPECT_FALSE(fs::is_symlink(dir_ / "out.png"));
  EXPECT_EQ(read_whole_file(dir_ / "out.png", 100), "image");
  EXPECT_EQ(names(), (std::vector<std::string>{"out.png", "victim"})) << "no temporary left";
}

TEST_F(FilesTest, AWriteCutShortByAFileSizeLimitFailsAndLeavesNothing) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    install_temporary_cleanup();  // ignores SIGXFSZ: the write fails instead of killing
    const rlimit limit{4096, 4096};
    setrlimit(RLIMIT_FSIZE, &limit);
    try {
      write_file_atomically(dir_ / "out.png", std::string(100000, 'x'));
    } catch (const std::runtime_error& e) {
      _exit(std::string(e.what()) == "cannot write " + (dir_ / "out.png").string() + ": File too large" ? 0 : 3);
    }
    _exit(4);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_TRUE(names().empty());
}

TEST_F(FilesTest, SigtermRemovesPendingTemporaries) {
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    install_temporary_cleanup();
    TemporaryFile tmp(dir_ / "out.exr");
    (void)!write(ready[1], "x", 1);
    for (;;) pause();
  }
  char c;
  ASSERT_EQ(read(ready[0], &c, 1), 1);
  EXPECT_EQ(names().size(), 1u);
  kill(child, SIGTERM);
  int status = 0;
  waitpid(child, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
  EXPECT_TRUE(names().empty());
}

TEST_F(FilesTest, ATemporaryOfADeadWriterIsRemovedByTheNextWrite) {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);  // its process id is now free
  put(dir_ / (".out.tmp-" + std::to_string(child) + "-0123456789abcdef.png"), "half");
  put(dir_ / (".out.tmp-" + std::to_string(getpid()) + "-0123456789abcdef.png"), "a live writer's");
  write_file_atomically(dir_ / "out.png", "whole");
  EXPECT_EQ(names(), (std::vector<std::string>{".out.tmp-" + std::to_string(getpid()) + "-0123456789abcdef.png", "out.png"}));
}

TEST_F(FilesTest, ACacheEntryIsTrustedOnlyWhileItsSealMatches) {
  const fs::path entry = dir_ / "tex.exr";
  put(entry, "texels");
  EXPECT_FALSE(cache_entry_sealed(entry, "key")) << "planted: no seal";
  seal_cache_entry(entry, "key");
  EXPECT_TRUE(cache_entry_sealed(entry, "key"));
  EXPECT_FALSE(cache_entry_sealed(entry, "another key"));
  put(entry, "texelz");
  EXPECT_FALSE(cache_entry_sealed(entry, "key")) << "changed after sealing";
}

TEST_F(FilesTest, ACacheFolderOthersMayWriteIsRefused) {
  fs::create_directories(dir_ / "shared");
  chmod((dir_ / "shared").c_str(), 0777);
  setenv("GLINT_TEST_CACHE", (dir_ / "shared").c_str(), 1);
  EXPECT_EQ(message_of([&] { file_cache_folder("GLINT_TEST_CACHE", "x"); }),
            "the cache folder " + (dir_ / "shared").string() + " may be written by any user; glint will not trust files in it");
  setenv("GLINT_TEST_CACHE", (dir_ / "mine").c_str(), 1);
  EXPECT_EQ(file_cache_folder("GLINT_TEST_CACHE", "x"), dir_ / "mine");
  unsetenv("GLINT_TEST_CACHE");
}

}  // namespace
}  // namespace glint
