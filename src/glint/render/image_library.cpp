#include "glint/render/image_library.h"

#include "glint/contract/plugin.h"

#include <dlfcn.h>

#include <stdexcept>

namespace glint {
namespace {

const ImageLibrary* load() {
  const auto path = module_directory() / "glint_oiio.so";
  // RTLD_LOCAL: OpenImageIO's many libraries stay out of the scope later plugins are bound in.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw std::runtime_error("cannot load glint's OpenImageIO module: " + std::string(dlerror()));
  using Entry = const ImageLibrary* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(handle, "glint_image_library"));
  if (!entry) throw std::runtime_error(path.string() + " is not glint's OpenImageIO module");
  return entry();  // the handle stays open for the process's life
}

}  // namespace

const ImageLibrary& image_library() {
  static const ImageLibrary* const library = load();  // a throw leaves it to the next call
  return *library;
}

}  // namespace glint
