// Colour management through OpenColorIO: the film is scene-linear (lin_srgb); display images go
// through a display/view transform of the shipped config, or of the user's $OCIO.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace glint {

class ColorManager {
 public:
  // Loads $OCIO when set, else the config shipped in share/glint/ocio. Throws on a bad config.
  ColorManager();
  ~ColorManager();

  std::string description() const;  // which config, from where
  std::vector<std::string> views(const std::string& display = "") const;
  std::string default_display() const;

  // Throws std::runtime_error naming what exists when the display or its view does not ("" means
  // the config's default), so a command line can be checked before any rendering.
  void check_display_view(const std::string& display, const std::string& view) const;

  // In place, on interleaved RGB floats in the scene-linear space. Throws as check_display_view
  // does.
  void to_display(std::vector<float>& rgb, const std::string& display, const std::string& view) const;

  // Whether the config has a colour space of that name, and the names it has.
  bool has_color_space(const std::string& name) const;
  std::vector<std::string> color_spaces() const;
  // In place: the first three of every `channels` floats, from the config's colour space `space`
  // into glint's working space (linear Rec.709), the way the description names. Images read as
  // a studio's colour spaces come in through the same config the output goes out through.
  void to_working_space(float* pixels, size_t count, int channels, const std::string& space) const;
  // What such converted pixels depend on besides the space: the config's file and contents.
  std::string config_identity() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace glint
