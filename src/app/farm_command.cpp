// glint farm: runs the Dask farm driver (tools/farm.py, installed as share/glint/farm.py) with
// this glint as the renderer its tasks run.
#include "cli.h"

#include <unistd.h>

#include <climits>
#include <cstring>

namespace glint::cli {

int farm(int argc, char** argv) {
  const auto script = data_directory() / "farm.py";
  if (!std::filesystem::is_regular_file(script))
    throw std::runtime_error("the farm driver is missing: " + script.string());
  char self[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) throw std::runtime_error("cannot find the glint executable");
  self[n] = '\0';
  std::vector<std::string> args{"python3", script.string(), "--glint", self};
  for (int i = 2; i < argc; ++i) args.emplace_back(argv[i]);
  std::vector<char*> c_args;
  for (auto& a : args) c_args.push_back(a.data());
  c_args.push_back(nullptr);
  execvp("python3", c_args.data());
  throw std::runtime_error(std::string("cannot start python3 for the farm driver: ") + std::strerror(errno));
}

}  // namespace glint::cli
