#include "render/png_io.hpp"

#include <png.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

namespace fracture::render {
namespace {

// libpng reports errors by longjmp. These handlers keep the message; the C-style
// functions below hold no C++ objects with destructors between setjmp and longjmp.
struct PngErrorState {
  char message[256] = "unknown libpng error";
};

[[noreturn]] void onPngError(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message);
  png_longjmp(png, 1);
}
void onPngWarning(png_structp, png_const_charp) {}  // e.g. benign iCCP warnings on read

// Returns false with state.message set on failure.
bool encodePng(FILE* file, const Rgb8Image& image, png_text* texts, int textCount, int level, PngErrorState& state) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, onPngError, onPngWarning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_compression_level(png, level);
  png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  if (textCount > 0) png_set_text(png, info, texts, textCount);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) png_write_row(png, image.pixel(0, y));
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

struct DecodeResult {
  png_uint_32 width = 0, height = 0;
};

// Every container is owned by the caller, so a longjmp out of libpng skips no destructor.
bool decodePng(FILE* file, std::vector<uint8_t>& pixels, std::vector<png_bytep>& rows, PngText& text,
               DecodeResult& size, PngErrorState& state) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, onPngError, onPngWarning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  png_infop endInfo = info ? png_create_info_struct(png) : nullptr;
  if (!info || !endInfo || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, &endInfo);
    return false;
  }
  png_init_io(png, file);
  png_read_info(png, info);
  png_set_expand(png);  // palette -> RGB, low-bit grey -> 8-bit, tRNS -> alpha
  png_set_strip_16(png);
  png_set_strip_alpha(png);
  png_set_gray_to_rgb(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  size.width = png_get_image_width(png, info);
  size.height = png_get_image_height(png, info);
  if (png_get_rowbytes(png, info) != size_t(size.width) * 3 || size.width > 1u << 15 || size.height > 1u << 15) {
    std::snprintf(state.message, sizeof state.message, "unsupported layout or size %ux%u", size.width, size.height);
    png_destroy_read_struct(&png, &info, &endInfo);
    return false;
  }
  pixels.resize(size_t(size.width) * size.height * 3);
  rows.resize(size.height);
  for (png_uint_32 y = 0; y < size.height; ++y) rows[y] = pixels.data() + size_t(y) * size.width * 3;
  png_read_image(png, rows.data());
  png_read_end(png, endInfo);
  for (png_infop i : {info, endInfo}) {
    png_textp texts = nullptr;
    int count = 0;
    png_get_text(png, i, &texts, &count);
    for (int k = 0; k < count; ++k)
      text.emplace_back(texts[k].key,
                        std::string(texts[k].text ? texts[k].text : "",
                                    texts[k].compression >= PNG_ITXT_COMPRESSION_NONE ? texts[k].itxt_length
                                                                                        : texts[k].text_length));
  }
  png_destroy_read_struct(&png, &info, &endInfo);
  return true;
}

[[noreturn]] void writeError(const std::string& path, const std::string& reason) {
  throw std::runtime_error("cannot write PNG '" + path + "': " + reason);
}

std::string temporaryPathFor(const std::filesystem::path& target) {
  // Dot-prefixed and unique per process and call, in the same folder so rename() is atomic.
  static std::atomic<unsigned> counter{0};
  // Built by appending: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string&&.
  std::string name = ".";
  name.append(target.filename().string()).append(".tmp").append(std::to_string(::getpid()));
  name.append("_").append(std::to_string(counter++));
  return (target.parent_path() / name).string();
}

}  // namespace

void writePng(const std::string& path, const Rgb8Image& image, const PngText& text, const PngWriteOptions& options) {
  if (image.width <= 0 || image.height <= 0 || image.rgb.size() != size_t(image.width) * size_t(image.height) * 3)
    writeError(path, "image is empty or its buffer does not match " + std::to_string(image.width) + "x" +
                         std::to_string(image.height));
  std::vector<png_text> texts(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    const std::string& key = text[i].first;
    if (key.empty() || key.size() > 79) writeError(path, "text key '" + key + "' must have 1-79 characters");
    texts[i] = {};
    // tEXt holds Latin-1 only; text with any byte above 0x7f (the caller's strings are
    // UTF-8) goes into an iTXt chunk, which is UTF-8 by definition (PNG spec 11.3.4.5).
    const std::string& value = text[i].second;
    const bool ascii = std::all_of(value.begin(), value.end(), [](char c) { return (unsigned char)c < 0x80; });
    texts[i].compression = ascii ? PNG_TEXT_COMPRESSION_NONE : PNG_ITXT_COMPRESSION_NONE;
    texts[i].key = const_cast<char*>(key.c_str());
    texts[i].text = const_cast<char*>(value.c_str());
    if (ascii)
      texts[i].text_length = value.size();
    else
      texts[i].itxt_length = value.size();
  }

  const std::filesystem::path target(path);
  const std::string temporary = temporaryPathFor(target.parent_path().empty() ? std::filesystem::path(".") / target : target);
  FILE* file = std::fopen(temporary.c_str(), "wb");
  if (!file) writeError(path, std::strerror(errno));

  PngErrorState state;
  std::string failure;
  errno = 0;
  if (!encodePng(file, image, texts.data(), int(texts.size()), std::clamp(options.compressionLevel, 0, 9), state)) {
    // libpng says only "Write Error"; errno tells why (e.g. "No space left on device").
    failure = state.message;
    if (errno != 0) failure.append(" (").append(std::strerror(errno)).append(")");
  }
  // A full disk often shows up only at flush or close, so every step is checked.
  if (failure.empty() && std::fflush(file) != 0) failure = std::strerror(errno);
  if (failure.empty() && ::fsync(::fileno(file)) != 0) failure = std::strerror(errno);
  if (std::fclose(file) != 0 && failure.empty()) failure = std::strerror(errno);
  if (failure.empty() && std::rename(temporary.c_str(), path.c_str()) != 0) failure = std::strerror(errno);
  if (!failure.empty()) {
    std::remove(temporary.c_str());
    writeError(path, failure);
  }
  // Make the rename itself durable; failure here cannot un-write the frame, so ignore it.
  const std::string folder = target.parent_path().empty() ? "." : target.parent_path().string();
  if (const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY); dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

PngFile readPng(const std::string& path) {
  FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw std::runtime_error("cannot read PNG '" + path + "': " + std::strerror(errno));
  unsigned char signature[8] = {};
  const bool isPng = std::fread(signature, 1, 8, file) == 8 && png_sig_cmp(signature, 0, 8) == 0;
  if (!isPng) {
    std::fclose(file);
    throw std::runtime_error("cannot read PNG '" + path + "': not a PNG file");
  }
  std::rewind(file);
  PngFile result;
  DecodeResult size;
  PngErrorState state;
  std::vector<uint8_t> pixels;
  std::vector<png_bytep> rows;
  const bool ok = decodePng(file, pixels, rows, result.text, size, state);
  std::fclose(file);
  if (!ok) throw std::runtime_error("cannot read PNG '" + path + "': " + state.message);
  result.image.width = int(size.width);
  result.image.height = int(size.height);
  result.image.rgb = std::move(pixels);
  return result;
}

}  // namespace fracture::render
