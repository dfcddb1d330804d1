#include "glint/render/png_file.h"

#include <png.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

namespace glint {
namespace {

// libpng reports errors by longjmp to the setjmp of the function that called it; nothing with a
// destructor is created between a setjmp and the libpng calls it guards.

void append(png_structp png, png_bytep data, png_size_t n) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), n);
}

void flush(png_structp) {}

// Quiet: the caller turns a failure into its own message (or into "no such chunk").
[[noreturn]] void fail_quietly(png_structp png, png_const_charp) { png_longjmp(png, 1); }
void ignore_warning(png_structp, png_const_charp) {}

// Writes into `out`; false when libpng fails (out of memory).
bool encode(std::string* out, int width, int height, int channels, const uint8_t* pixels, png_text* text,
            int text_count, png_bytep* rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, fail_quietly, ignore_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  static const int kColorType[] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA, PNG_COLOR_TYPE_RGB,
                                   PNG_COLOR_TYPE_RGB_ALPHA};
  png_set_write_fn(png, out, append, flush);
  png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8, kColorType[channels - 1], PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (text_count) png_set_text(png, info, text, text_count);
  for (int y = 0; y < height; ++y) rows[y] = const_cast<png_bytep>(pixels + size_t(y) * width * channels);
  png_set_rows(png, info, rows);
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

// Copies the chunk's text into `value` (a buffer the caller owns); false when unreadable.
bool find_text(std::FILE* file, const char* key, std::string* value) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, fail_quietly, ignore_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, file);
  png_read_info(png, info);  // the text chunks before the pixels
  png_textp text = nullptr;
  const int n = png_get_text(png, info, &text, nullptr);
  for (int i = 0; i < n; ++i)
    if (std::strcmp(text[i].key, key) == 0) value->assign(text[i].text, text[i].text_length);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

double find_gamma(std::FILE* file) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, fail_quietly, ignore_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return 0;
  }
  png_init_io(png, file);
  png_read_info(png, info);
  double result = 0, gamma = 0;
  int intent = 0;
  if (png_get_sRGB(png, info, &intent))
    result = kPngSrgb;
  else if (png_get_gAMA(png, info, &gamma) && gamma > 0)
    result = 1 / gamma;
  png_destroy_read_struct(&png, &info, nullptr);
  return result;
}

}  // namespace

std::string encode_png(int width, int height, int channels, const uint8_t* pixels, const Metadata& metadata) {
  if (channels < 1 || channels > 4) throw std::invalid_argument("PNG takes 1 to 4 channels");
  std::vector<png_text> text(metadata.size());
  for (size_t i = 0; i < metadata.size(); ++i) {
    text[i] = png_text{};
    text[i].compression = PNG_TEXT_COMPRESSION_NONE;
    text[i].key = const_cast<char*>(metadata[i].first.c_str());
    text[i].text = const_cast<char*>(metadata[i].second.c_str());
    text[i].text_length = metadata[i].second.size();
  }
  std::vector<png_bytep> rows(static_cast<size_t>(height));
  std::string out;
  if (!encode(&out, width, height, channels, pixels, text.data(), int(text.size()), rows.data()))
    throw std::runtime_error("libpng could not encode the image");
  return out;
}

std::string read_png_text(const std::filesystem::path& path, const std::string& key) {
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
  std::string value;
  if (!file || !find_text(file.get(), key.c_str(), &value)) return "";
  return value;
}

double read_png_gamma(const std::filesystem::path& path) {
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
  return file ? find_gamma(file.get()) : 0;
}

}  // namespace glint
