// ImageLibrary on OpenImageIO: reading any format it knows, writing the formats glint does not
// write itself, maketx, and the TextureSystem.
#include "glint/contract/files.h"
#include "glint/oiio/oiio_module.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebufalgo.h>

#include <sstream>
#include <stdexcept>

namespace glint::oiio {
namespace {

// `what` begins its errors: "cannot read " or, for textures, "cannot read image ".
// `config`: OpenImageIO's open options, or null.
std::unique_ptr<OIIO::ImageInput> open_input(const std::filesystem::path& path, const std::string& what,
                                             const OIIO::ImageSpec* config = nullptr) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw std::runtime_error(what + path.string() + ": no such file");
  if (!std::filesystem::is_regular_file(path, ec))
    throw std::runtime_error(what + path.string() + ": not a regular file");
  auto in = OIIO::ImageInput::open(path.string(), config);
  if (!in) throw std::runtime_error(what + path.string() + ": " + OIIO::geterror());
  check_image_size(path, in->spec().width, in->spec().height, in->spec().nchannels);
  return in;
}

class Library : public ImageLibrary {
 public:
  Image read(const std::filesystem::path& path) const override {
    // Colours as the file stores them: a PNG's straight alpha is not multiplied in.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = open_input(path, "cannot read ", &config);
    const OIIO::ImageSpec& spec = in->spec();
    Image image;
    image.width = spec.width;
    image.height = spec.height;
    image.channels = spec.nchannels;
    image.channel_names = spec.channelnames;
    image.pixels.resize(size_t(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data()))
      throw std::runtime_error("cannot read " + path.string() + ": " + in->geterror());
    return image;
  }

  ImageInfo info(const std::filesystem::path& path) const override {
    const OIIO::ImageSpec spec = open_input(path, "cannot read image ")->spec();
    return {spec.width, spec.height, spec.nchannels, spec.format.is_floating_point()};
  }

  std::string attribute(const std::filesystem::path& path, const std::string& name) const override {
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) {
      OIIO::geterror();  // clear it
      return "";
    }
    return in->spec().get_string_attribute(name);
  }

  bool writes(const std::string& extension) const override {
    if (OIIO::ImageOutput::create("image." + extension)) return true;
    OIIO::geterror();  // clear it
    return false;
  }

  // Encodes in memory where the format's writer can (TIFF, JPEG, ...), so that every byte reaches
  // the disk through write_file_atomically's checked writes; other writers get an exclusive
  // temporary by name.
  void write(const std::filesystem::path& path, int width, int height, const std::vector<std::string>& names,
             PixelType type, const void* pixels, const Metadata& metadata, bool scene_linear) const override {
    auto out = OIIO::ImageOutput::create(path.string());
    if (!out)
      throw std::runtime_error("cannot write " + path.string() + ": no image format for \"" +
                               path.extension().string() + "\"");
    const OIIO::TypeDesc format = type == PixelType::Float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
    OIIO::ImageSpec spec(width, height, int(names.size()), format);
    spec.channelnames = names;
    spec.attribute("Software", "glint");
    for (const auto& [key, value] : metadata) spec.attribute(key, value);
    if (format == OIIO::TypeDesc::FLOAT) spec.attribute("compression", "zip");
    if (scene_linear) {
      const float rec709[8] = {0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f};
      spec.attribute("chromaticities", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8), rec709);
      spec.attribute("glint:colorspace", "lin_srgb");
    }
    const auto fail = [&](const std::string& why) { throw std::runtime_error("cannot write " + path.string() + ": " + why); };
    if (out->supports("ioproxy")) {
      std::vector<unsigned char> bytes;
      OIIO::Filesystem::IOVecOutput memory(bytes);
      if (!out->set_ioproxy(&memory) || !out->open(path.string(), spec) || !out->write_image(format, pixels) ||
          !out->close())
        fail(out->geterror());
      write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
      return;
    }
    TemporaryFile tmp(path);
    if (!out->open(tmp.path().string(), spec) || !out->write_image(format, pixels) || !out->close())
      fail(out->geterror());
    tmp.commit();
  }

  void make_texture(const std::filesystem::path& in, const std::filesystem::path& out, const std::string& from,
                    const std::string& to, const std::filesystem::path& ocio_config, bool environment) const override {
    OIIO::ImageSpec config;
    config.format = OIIO::TypeDesc::HALF;
    config.tile_width = config.tile_height = 64;
    config.attribute("compression", "zip");
    config.attribute("maketx:filtername", "box");
    if (!from.empty()) {
      config.attribute("maketx:incolorspace", from);
      config.attribute("maketx:outcolorspace", to);
      config.attribute("maketx:colorconfig", ocio_config.string());
    }
    config.attribute("maketx:fileformatname", "exr");
    // Written under an exclusive temporary name and renamed: a reader never sees half a texture.
    TemporaryFile tmp(out);
    std::ostringstream log;
    const auto mode = environment ? OIIO::ImageBufAlgo::MakeTxEnvLatl : OIIO::ImageBufAlgo::MakeTxTexture;
    if (!OIIO::ImageBufAlgo::make_texture(mode, in.string(), tmp.path().string(), config, &log))
      throw std::runtime_error("cannot make a texture of " + in.string() + ": " + OIIO::geterror());
    tmp.commit();
  }

  std::unique_ptr<TextureBackend> texture_backend() const override { return make_textures(); }
};

}  // namespace
}  // namespace glint::oiio

extern "C" __attribute__((visibility("default"))) const glint::ImageLibrary* glint_image_library() {
  static const glint::oiio::Library library;
  return &library;
}
