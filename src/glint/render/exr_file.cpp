#include "glint/render/exr_file.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <climits>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace glint {
namespace {

// An in-memory file, so that every byte reaches the disk through write_file_atomically.
class MemoryStream : public Imf::OStream {
 public:
  MemoryStream() : Imf::OStream("memory") {}
  void write(const char c[], int n) override {
    if (position_ + size_t(n) > bytes_.size()) bytes_.resize(position_ + size_t(n));
    std::memcpy(&bytes_[position_], c, size_t(n));
    position_ += size_t(n);
  }
  uint64_t tellp() override { return position_; }
  void seekp(uint64_t position) override { position_ = size_t(position); }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
  size_t position_ = 0;
};

// OpenEXR compresses and decompresses blocks of lines on a thread pool of its own: as many
// threads as glint may use (--threads), set once. The bytes do not depend on the count.
int exr_threads() {
  static std::once_flag once;
  static int threads = 1;
  std::call_once(once, [] {
    threads = int(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
    Imf::setGlobalThreadCount(threads);
  });
  return threads;
}

Imath::Box2i data_window(const ExrLayout& l) { return {{l.x, l.y}, {l.x + l.width - 1, l.y + l.height - 1}}; }

// The slices of `layout`'s channels over interleaved words at `pixels`.
Imf::FrameBuffer frame_buffer(const ExrLayout& layout, const char* pixels) {
  Imf::FrameBuffer fb;
  const size_t pixel = 4 * layout.channels.size();
  for (size_t c = 0; c < layout.channels.size(); ++c) {
    const ExrChannel& ch = layout.channels[c];
    fb.insert(ch.name, Imf::Slice::Make(ch.uint ? Imf::UINT : Imf::FLOAT, pixels + 4 * c, data_window(layout), pixel,
                                        pixel * size_t(layout.width)));
  }
  return fb;
}

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& why) {
  throw std::runtime_error("cannot read " + path.string() + ": " + why);
}

}  // namespace

std::string encode_exr(const ExrLayout& layout, const void* pixels, const Metadata& strings, bool rec709) {
  const int full_width = layout.full_width ? layout.full_width : layout.width;
  const int full_height = layout.full_height ? layout.full_height : layout.height;
  Imf::Header header(Imath::Box2i({0, 0}, {full_width - 1, full_height - 1}), data_window(layout), 1, {0, 0}, 1,
                     Imf::INCREASING_Y, Imf::ZIP_COMPRESSION);
  for (const ExrChannel& ch : layout.channels) header.channels().insert(ch.name, Imf::Channel(ch.uint ? Imf::UINT : Imf::FLOAT));
  for (const auto& [key, value] : strings) header.insert(key, Imf::StringAttribute(value));
  if (rec709)  // the film's working space: linear, Rec.709 primaries, D65 white
    Imf::addChromaticities(header, Imf::Chromaticities({0.64f, 0.33f}, {0.30f, 0.60f}, {0.15f, 0.06f},
                                                       {0.3127f, 0.3290f}));
  MemoryStream memory;
  {
    Imf::OutputFile file(memory, header, exr_threads());
    file.setFrameBuffer(frame_buffer(layout, static_cast<const char*>(pixels)));
    file.writePixels(layout.height);
  }
  return memory.take();
}

ExrHeader read_exr_header(const std::filesystem::path& path) {
  ExrHeader out;
  ExrLayout& l = out.layout;
  try {
    Imf::InputFile file(path.c_str());
    const Imf::Header& h = file.header();
    const Imath::Box2i data = h.dataWindow(), display = h.displayWindow();
    l.x = data.min.x, l.y = data.min.y;
    l.width = int(std::min<int64_t>(int64_t(data.max.x) - data.min.x + 1, INT32_MAX));
    l.height = int(std::min<int64_t>(int64_t(data.max.y) - data.min.y + 1, INT32_MAX));
    if (display.min.x == 0 && display.min.y == 0)
      l.full_width = int(std::min<int64_t>(int64_t(display.max.x) + 1, INT32_MAX)),
      l.full_height = int(std::min<int64_t>(int64_t(display.max.y) + 1, INT32_MAX));
    for (auto it = h.channels().begin(); it != h.channels().end(); ++it)
      l.channels.push_back({it.name(), it.channel().type == Imf::UINT});
    for (auto it = h.begin(); it != h.end(); ++it)
      if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute())) out.strings[it.name()] = s->value();
  } catch (const std::exception& e) {
    fail(path, e.what());
  }
  check_image_size(path, l.width, l.height, int64_t(l.channels.size()));
  if (l.full_width || l.full_height) check_image_size(path, l.full_width, l.full_height, 1);
  return out;
}

std::vector<uint32_t> read_exr_pixels(const std::filesystem::path& path, const ExrLayout& layout) {
  check_image_size(path, layout.width, layout.height, int64_t(layout.channels.size()));
  std::vector<uint32_t> words(size_t(layout.width) * layout.height * layout.channels.size());
  bool same_window = true;
  try {
    Imf::InputFile file(path.c_str(), exr_threads());
    same_window = file.header().dataWindow() == data_window(layout);
    if (same_window) {
      file.setFrameBuffer(frame_buffer(layout, reinterpret_cast<const char*>(words.data())));
      file.readPixels(layout.y, layout.y + layout.height - 1);
    }
  } catch (const std::exception& e) {
    fail(path, e.what());
  }
  if (!same_window) fail(path, "its data window is not the one its header gave");
  return words;
}

}  // namespace glint
