#include "glint/render/color.h"

#include "glint/contract/plugin.h"

#include <OpenColorIO/OpenColorIO.h>

#include <cstdlib>
#include <stdexcept>

namespace OCIO = OCIO_NAMESPACE;

namespace glint {

struct ColorManager::Impl {
  OCIO::ConstConfigRcPtr config;
  std::string source;
};

ColorManager::ColorManager() : impl_(std::make_unique<Impl>()) {
  const char* env = std::getenv("OCIO");
  try {
    if (env && *env) {
      impl_->config = OCIO::Config::CreateFromFile(env);
      impl_->source = std::string(env) + " (from $OCIO)";
    } else {
      const auto path = data_directory() / "ocio" / "config.ocio";
      impl_->config = OCIO::Config::CreateFromFile(path.c_str());
      impl_->source = path.string() + " (shipped with glint)";
    }
  } catch (const OCIO::Exception& e) {
    throw std::runtime_error(std::string("cannot load the OpenColorIO config: ") + e.what());
  }
}

ColorManager::~ColorManager() = default;

std::string ColorManager::description() const { return "OpenColorIO config " + impl_->source; }

std::string ColorManager::default_display() const { return impl_->config->getDefaultDisplay(); }

std::vector<std::string> ColorManager::views(const std::string& display) const {
  const std::string d = display.empty() ? default_display() : display;
  std::vector<std::string> out;
  for (int i = 0; i < impl_->config->getNumViews(d.c_str()); ++i) out.emplace_back(impl_->config->getView(d.c_str(), i));
  return out;
}

void ColorManager::to_display(std::vector<float>& rgb, const std::string& display, const std::string& view) const {
  const std::string d = display.empty() ? default_display() : display;
  const std::string v = view.empty() ? impl_->config->getDefaultView(d.c_str()) : view;
  const auto known = views(d);
  if (std::find(known.begin(), known.end(), v) == known.end()) {
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    throw std::runtime_error("display \"" + d + "\" has no view \"" + v + "\" (views: " + list + ")");
  }
  try {
    auto transform = OCIO::DisplayViewTransform::Create();
    transform->setSrc(OCIO::ROLE_SCENE_LINEAR);
    transform->setDisplay(d.c_str());
    transform->setView(v.c_str());
    auto processor = impl_->config->getProcessor(transform)->getDefaultCPUProcessor();
    OCIO::PackedImageDesc image(rgb.data(), long(rgb.size() / 3), 1, 3);
    processor->apply(image);
  } catch (const OCIO::Exception& e) {
    throw std::runtime_error("colour transform to " + d + "/" + v + " failed: " + e.what());
  }
}

}  // namespace glint
