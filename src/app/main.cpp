// glint: the command line.
#include "cli.h"
#include "log.h"

#include "glint/contract/files.h"

#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>

namespace {

const char* kUsage = R"(glint: a ray tracer built on Embree

usage:
  glint --version
  glint COMMAND --help
  glint render PATH... [-o OUTDIR] [--spp N] [--threads N] [--seed S] [--resolution WxH]
                       [--set KEY=VALUE]... [--integrator NAME] [--display D] [--view V]
                       [--format LIST] [--tile I/N] [--spp-range A:B] [--resume]
                       [--texture-cache-mb MB] [--texture-stats] [--stats] [--time-limit SECONDS]
                       [--pov-include DIR]... [--pov-lenient] [--camera C]
  glint convert SCENE -o OUT.json [--set KEY=VALUE]... [--integrator NAME] [--pov-include DIR]...
                                  [--pov-lenient] [--camera C]
  glint merge PARTS... -o OUT [--format LIST]
  glint farm DIR|SCENE... [--tiles N | --passes N] [--local WORKERS | --scheduler ADDRESS]
                          [-o OUTDIR] [--format LIST] [--retries N] [--emit-commands]
                          [--spp N] [--resolution WxH] [--seed S] [--set KEY=VALUE]... [--threads N]
                          [--integrator NAME] [--camera C] [--pov-include DIR]...
                          [--log-file FILE]
  glint info SCENE|IMAGE
  glint info --json PATH... [--resolve] [--geometry] [-o OUTDIR] [--tiles N | --passes N]
                            [--spp N] [--resolution WxH] [--seed S] [--set KEY=VALUE]...
                            [--integrator NAME] [--camera C]
  glint compare A B [--diff OUT] [--threshold T] [--metric rmse|flip] [--ppd N] [--mixed]
  glint plugins [--describe NAME] [--markdown] [--json]
  glint synth EXAMPLE -o OUT --size WxH [--seed S] [--tileable] [--levels N] [--iterations N]
  glint maketx IN OUT [--colorspace auto|sRGB|linear|raw|NAME] [--environment]

every command takes --plugin-path DIR (repeatable; GLINT_PLUGIN_PATH adds folders too), -q/--quiet
  (errors and warnings only), -v/--verbose (details too) and --log-file FILE (appends every message
  shown, with its UTC time, and plain progress lines).
scenes: glint JSON (.json), glTF with a camera (.gltf, .glb), POV-Ray 3.7 (.pov; --set clock=T,
  standard includes from --pov-include, GLINT_POV_INCLUDE or POV-Ray's install).
files a scene names: inside the scene's folder; --allow-path DIR (repeatable) or GLINT_ALLOW_PATH
  (DIR:DIR...) allows more, for render, convert, info and farm.
exit status: 0 success, 1 bad command line, 2 a scene or image failed, 130/143 render stopped by
  SIGINT/SIGTERM (the finished tiles saved; --resume goes on).
)";

// The usage lines of one command (its line and the deeper-indented ones after it) and the
// notes that close the text, or "" for a command the text does not name.
std::string command_usage(const std::string& command) {
  std::istringstream lines(kUsage);
  std::string line, out;
  bool in = false, notes = false;
  while (std::getline(lines, line)) {
    if (line.rfind("  glint ", 0) == 0) {
      in = line.rfind("  glint " + command + " ", 0) == 0 || line == "  glint " + command;
    } else if (line.rfind("    ", 0) != 0) {
      in = false;
    }
    if (line.rfind("every command", 0) == 0) notes = true;
    if (in || (notes && !out.empty())) out += line + "\n";
  }
  return out.empty() ? out : "usage:\n" + out;
}

bool asks_for_help(int argc, char** argv) {
  for (int i = 2; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  glint::install_temporary_cleanup();  // and a file-size limit becomes a write error, not a kill
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? glint::cli::kExitUsage : 0;
  }
  if (!std::strcmp(argv[1], "--version")) return glint::cli::version();
  const std::string command = argv[1];
  if (asks_for_help(argc, argv)) {
    const std::string usage = command_usage(command);
    if (!usage.empty()) {
      std::fputs(usage.c_str(), stdout);
      return 0;
    }
  }
  try {
    if (command != "farm") glint::cli::configure_log(argc, argv);  // the farm hands them to its tasks
    if (command == "render") return glint::cli::render(argc, argv);
    if (command == "info") return glint::cli::info(argc, argv);
    if (command == "compare") return glint::cli::compare(argc, argv);
    if (command == "plugins") return glint::cli::plugins(argc, argv);
    if (command == "merge") return glint::cli::merge(argc, argv);
    if (command == "farm") return glint::cli::farm(argc, argv);
    if (command == "synth") return glint::cli::synth(argc, argv);
    if (command == "maketx") return glint::cli::maketx(argc, argv);
    if (command == "convert") return glint::cli::convert(argc, argv);
    const std::string usage = kUsage;
    glint::cli::log_error("glint: unknown command \"" + glint::cli::printable(command) + "\"\n\n" +
                          usage.substr(0, usage.size() - 1));
    return glint::cli::kExitUsage;
  } catch (const glint::cli::UsageError& e) {
    glint::cli::log_error("glint " + command + ": " + glint::cli::printable(e.what()));
    return glint::cli::kExitUsage;
  } catch (const std::exception& e) {
    glint::cli::log_error("glint " + command + ": " + glint::cli::printable(glint::cli::describe(e)));
    return glint::cli::kExitFailed;
  }
}
