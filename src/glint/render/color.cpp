#include "glint/render/color.h"

#include "glint/contract/plugin.h"

#include <OpenColorIO/OpenColorIO.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <tuple>
#include <stdexcept>

namespace OCIO = OCIO_NAMESPACE;

namespace glint {

// glint renders in linear Rec.709 primaries, D65 white. A config whose scene_linear is something
// else (ACEScg in an ACES studio config) must be told so: these are the ways in, best first.
const char* const kRec709Names[] = {"lin_srgb", "Linear Rec.709 (sRGB)", "lin_rec709", "Utility - Linear - sRGB",
                                    "Linear BT.709", "srgb_linear", "lin_rec709_srgb"};
// Linear Rec.709 to CIE XYZ (D65), and to ACES2065-1 (AP0, D60 by a Bradford adaptation).
const double kRec709ToXyz[16] = {0.4123908, 0.3575843, 0.1804808, 0, 0.2126390, 0.7151687, 0.0721923, 0,
                                 0.0193308, 0.1191948, 0.9505322, 0, 0, 0, 0, 1};
const double kRec709ToAp0[16] = {0.4397010, 0.3829780, 0.1773350, 0, 0.0897923, 0.8134230, 0.0967616, 0,
                                 0.0175440, 0.1115440, 0.8707040, 0, 0, 0, 0, 1};

struct ColorManager::Impl {
  OCIO::ConstConfigRcPtr config;
  std::string source;
  // How glint's pixels enter the config: from `space` after `matrix` (nullptr: none); `space`
  // empty means scene_linear as it is.
  std::string space;
  const double* matrix = nullptr;
  std::string how;  // for the description

  OCIO::TransformRcPtr to_space() const {  // glint's working space to `space`
    auto m = OCIO::MatrixTransform::Create();
    m->setMatrix(matrix);
    return m;
  }

  // True when glint's working space already is the config's scene_linear (probed, so that the
  // shipped config and any Rec.709 config keep their exact output).
  bool working_is_scene_linear() const {
    if (space.empty()) return true;
    auto group = OCIO::GroupTransform::Create();
    if (matrix) group->appendTransform(to_space());
    auto cs = OCIO::ColorSpaceTransform::Create();
    cs->setSrc(space.c_str());
    cs->setDst(OCIO::ROLE_SCENE_LINEAR);
    group->appendTransform(cs);
    float probe[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0.18f, 0.5f, 2.0f};
    const float expected[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0.18f, 0.5f, 2.0f};
    OCIO::PackedImageDesc image(probe, 4, 1, 3);
    config->getProcessor(group)->getDefaultCPUProcessor()->apply(image);
    for (int i = 0; i < 12; ++i)
      if (std::abs(probe[i] - expected[i]) > 1e-5f) return false;
    return true;
  }

  void find_working_space() {
    for (const char* name : kRec709Names)
      if (config->getColorSpace(name)) {
        space = name;
        how = "glint's linear Rec.709 is its \"" + space + "\"";
        break;
      }
    if (space.empty()) {
      for (auto [role, m, what] : {std::tuple(OCIO::ROLE_INTERCHANGE_DISPLAY, kRec709ToXyz, "CIE XYZ D65"),
                                   std::tuple(OCIO::ROLE_INTERCHANGE_SCENE, kRec709ToAp0, "ACES2065-1")})
        if (config->hasRole(role)) {
          space = role;
          matrix = m;
          how = std::string("glint's linear Rec.709 enters it as ") + what + " (role " + role + ")";
          break;
        }
    }
    if (space.empty()) {
      how = "it names no linear Rec.709 space and no interchange role: scene_linear is taken to be linear Rec.709";
      return;
    }
    if (working_is_scene_linear()) {
      space.clear();
      matrix = nullptr;
      how = "its scene_linear is glint's linear Rec.709";
    }
  }
};

ColorManager::ColorManager() : impl_(std::make_unique<Impl>()) {
  const char* env = std::getenv("OCIO");
  try {
    if (env && *env) {
      if (std::string(env).rfind("ocio://", 0) == 0)
        throw std::runtime_error(std::string("cannot load the OpenColorIO config ") + env +
                                 " (from $OCIO): built-in configs (ocio://...) need OpenColorIO 2.2 or later, and "
                                 "this glint is built with " + OCIO_VERSION_FULL_STR + "; set OCIO to a config file");
      impl_->config = OCIO::Config::CreateFromFile(env);
      impl_->source = std::string(env) + " (from $OCIO)";
    } else {
      const auto path = data_directory() / "ocio" / "config.ocio";
      impl_->config = OCIO::Config::CreateFromFile(path.c_str());
      impl_->source = path.string() + " (shipped with glint)";
    }
    impl_->find_working_space();
  } catch (const OCIO::Exception& e) {
    throw std::runtime_error(std::string("cannot load the OpenColorIO config: ") + e.what());
  }
}

ColorManager::~ColorManager() = default;

std::string ColorManager::description() const { return "OpenColorIO config " + impl_->source + "; " + impl_->how; }

std::string ColorManager::default_display() const { return impl_->config->getDefaultDisplay(); }

std::vector<std::string> ColorManager::views(const std::string& display) const {
  const std::string d = display.empty() ? default_display() : display;
  std::vector<std::string> out;
  for (int i = 0; i < impl_->config->getNumViews(d.c_str()); ++i) out.emplace_back(impl_->config->getView(d.c_str(), i));
  return out;
}

void ColorManager::check_display_view(const std::string& display, const std::string& view) const {
  const std::string d = display.empty() ? default_display() : display;
  std::string list;
  bool found = false;
  for (int i = 0; i < impl_->config->getNumDisplays(); ++i) {
    const std::string name = impl_->config->getDisplay(i);
    list += (list.empty() ? "" : ", ") + name;
    found = found || name == d;
  }
  if (!found) throw std::runtime_error("the OpenColorIO config has no display \"" + d + "\" (displays: " + list + ")");
  const auto known = views(d);
  if (known.empty())
    throw std::runtime_error("display \"" + d + "\" of the OpenColorIO config has no views; choose another with --display");
  const std::string v = view.empty() ? impl_->config->getDefaultView(d.c_str()) : view;
  if (std::find(known.begin(), known.end(), v) == known.end()) {
    list.clear();
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    throw std::runtime_error("display \"" + d + "\" has no view \"" + v + "\" (views: " + list + ")");
  }
}

void ColorManager::to_display(std::vector<float>& rgb, const std::string& display, const std::string& view) const {
  check_display_view(display, view);
  const std::string d = display.empty() ? default_display() : display;
  const std::string v = view.empty() ? impl_->config->getDefaultView(d.c_str()) : view;
  try {
    auto transform = OCIO::DisplayViewTransform::Create();
    transform->setSrc(impl_->space.empty() ? OCIO::ROLE_SCENE_LINEAR : impl_->space.c_str());
    transform->setDisplay(d.c_str());
    transform->setView(v.c_str());
    OCIO::ConstTransformRcPtr whole = transform;
    if (impl_->matrix) {
      auto group = OCIO::GroupTransform::Create();
      group->appendTransform(impl_->to_space());
      group->appendTransform(transform);
      whole = group;
    }
    auto processor = impl_->config->getProcessor(whole)->getDefaultCPUProcessor();
    OCIO::PackedImageDesc image(rgb.data(), long(rgb.size() / 3), 1, 3);
    processor->apply(image);
  } catch (const OCIO::Exception& e) {
    throw std::runtime_error("colour transform to " + d + "/" + v + " failed: " + e.what());
  }
}

bool ColorManager::has_color_space(const std::string& name) const {
  return !name.empty() && impl_->config->getColorSpace(name.c_str()) != nullptr;
}

std::vector<std::string> ColorManager::color_spaces() const {
  std::vector<std::string> out;
  for (int i = 0; i < impl_->config->getNumColorSpaces(); ++i) out.emplace_back(impl_->config->getColorSpaceNameByIndex(i));
  return out;
}

void ColorManager::to_working_space(float* pixels, size_t count, int channels, const std::string& space) const {
  if (!has_color_space(space)) throw std::runtime_error("the OpenColorIO config has no colour space \"" + space + "\"");
  try {
    auto group = OCIO::GroupTransform::Create();
    auto cs = OCIO::ColorSpaceTransform::Create();
    cs->setSrc(space.c_str());
    cs->setDst(impl_->space.empty() ? OCIO::ROLE_SCENE_LINEAR : impl_->space.c_str());
    group->appendTransform(cs);
    if (impl_->matrix) {  // out of the interchange space, back to Rec.709
      auto back = impl_->to_space();
      back->setDirection(OCIO::TRANSFORM_DIR_INVERSE);
      group->appendTransform(back);
    }
    auto processor = impl_->config->getProcessor(group)->getDefaultCPUProcessor();
    const long bytes_per_pixel = long(sizeof(float)) * channels;
    OCIO::PackedImageDesc image(pixels, long(count), 1, 3, OCIO::BIT_DEPTH_F32, sizeof(float), bytes_per_pixel,
                                bytes_per_pixel * long(count));
    processor->apply(image);
  } catch (const OCIO::Exception& e) {
    throw std::runtime_error("colour transform from " + space + " failed: " + e.what());
  }
}

std::string ColorManager::config_identity() const { return impl_->source + "|" + impl_->config->getCacheID(); }

}  // namespace glint
