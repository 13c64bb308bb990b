#include <png.h>

#include <cctype>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "pdr_driver/printable_text.h"
#include "pdr_localization/io/map_io.h"

namespace pdr_localization {
namespace io {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw MapError(path + ": " + what);
}

// Next whitespace-separated token of a PNM header, skipping '#' comments.
std::string pnmToken(std::istream& in, const std::string& path, const char* field) {
  std::string token;
  int c;
  while ((c = in.get()) != EOF) {
    if (c == '#') {
      while ((c = in.get()) != EOF && c != '\n') {
      }
      continue;
    }
    if (std::isspace(c)) {
      if (!token.empty()) break;
      continue;
    }
    token.push_back(static_cast<char>(c));
  }
  if (token.empty()) fail(path, std::string("PGM header: missing ") + field);
  return token;
}

int pnmInt(std::istream& in, const std::string& path, const char* field, int lo, int hi) {
  const std::string t = pnmToken(in, path, field);
  char* end = nullptr;
  const long v = std::strtol(t.c_str(), &end, 10);
  if (*end != '\0' || v < lo || v > hi) {
    fail(path, std::string("PGM header: ") + field + " '" +
                   pdr_driver::printable(t, pdr_driver::kQuotedBytes) + "' is not an integer in [" +
                   std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return static_cast<int>(v);
}

}  // namespace

RasterImage readPgm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open image file");
  const std::string magic = pnmToken(in, path, "magic number");
  if (magic != "P5" && magic != "P2")
    fail(path,
         "not a PGM file (magic '" + pdr_driver::printable(magic, pdr_driver::kQuotedBytes) + "')");
  RasterImage img;
  img.width = pnmInt(in, path, "width", 1, 1 << 20);
  img.height = pnmInt(in, path, "height", 1, 1 << 20);
  const int maxval = pnmInt(in, path, "maxval", 1, 65535);
  img.channels = 1;
  img.has_alpha = false;
  const std::size_t n = static_cast<std::size_t>(img.width) * img.height;
  // The pixels the header promises must fit in what the file holds before they are allocated: a
  // corrupt or cut header (1000000 x 1000000) would otherwise ask for a terabyte (std::bad_alloc,
  // naming no file). P5 holds 1 or 2 bytes a pixel, P2 at least a digit and a separator.
  const std::streamoff start = in.tellg();
  in.seekg(0, std::ios::end);
  const std::size_t left = static_cast<std::size_t>(in.tellg() - start);
  in.seekg(start);
  const std::size_t need = magic == "P5" ? n * (maxval > 255 ? 2 : 1) : 2 * n - 1;
  if (left < need) {
    fail(path, "truncated PGM data: " + std::to_string(img.width) + " x " +
                   std::to_string(img.height) + " pixels need " +
                   (magic == "P5" ? "" : "at least ") + std::to_string(need) + " bytes, got " +
                   std::to_string(left));
  }
  img.pixels.resize(n);
  auto scale = [maxval](int v) {
    return static_cast<uint8_t>(maxval == 255 ? v : (v > maxval ? 255 : v * 255 / maxval));
  };
  if (magic == "P5") {
    // Exactly one whitespace byte after maxval was consumed by pnmToken.
    const int bytes = maxval > 255 ? 2 : 1;
    std::vector<unsigned char> raw(n * bytes);
    in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size()));
    if (static_cast<std::size_t>(in.gcount()) != raw.size()) {
      fail(path, "truncated PGM data: expected " + std::to_string(raw.size()) + " bytes, got " +
                     std::to_string(in.gcount()));
    }
    for (std::size_t k = 0; k < n; ++k) {
      const int v = bytes == 2 ? (raw[2 * k] << 8) | raw[2 * k + 1] : raw[k];
      img.pixels[k] = scale(v);
    }
  } else {
    for (std::size_t k = 0; k < n; ++k) {
      std::string t;
      if (!(in >> t)) fail(path, "truncated PGM data at pixel " + std::to_string(k));
      char* end = nullptr;
      const long v = std::strtol(t.c_str(), &end, 10);
      if (*end != '\0' || v < 0 || v > maxval) {
        fail(path, "PGM pixel " + std::to_string(k) + " '" +
                       pdr_driver::printable(t, pdr_driver::kQuotedBytes) +
                       "' is outside [0, maxval]");
      }
      img.pixels[k] = scale(static_cast<int>(v));
    }
  }
  return img;
}

namespace {
struct PngErrorState {
  std::string message;
};
void pngError(png_structp png, png_const_charp msg) {
  auto* st = static_cast<PngErrorState*>(png_get_error_ptr(png));
  if (st) st->message = msg;
  longjmp(png_jmpbuf(png), 1);
}
void pngWarning(png_structp, png_const_charp) {}
}  // namespace

RasterImage readPng(const std::string& path) {
  std::FILE* fp = std::fopen(path.c_str(), "rb");
  if (!fp) fail(path, "cannot open image file");
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(fp, &std::fclose);
  unsigned char sig[8];
  if (std::fread(sig, 1, 8, fp) != 8 || png_sig_cmp(sig, 0, 8) != 0) fail(path, "not a PNG file");
  PngErrorState state;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, pngError, pngWarning);
  if (!png) fail(path, "libpng: out of memory");
  png_infop info = png_create_info_struct(png);
  RasterImage img;
  std::vector<png_bytep> rows;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    fail(path, "unreadable PNG: " + state.message);
  }
  png_init_io(png, fp);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  {
    // A header promising more pixel data than the file can hold (deflate expands at most 1032:1)
    // is corrupt or cut: refused before the image is allocated (a 69-byte file saying 900000 x
    // 900000 asked for 3 TB, std::bad_alloc naming no file).
    const png_uint_32 width = png_get_image_width(png, info);
    const png_uint_32 height = png_get_image_height(png, info);
    const double raw = (static_cast<double>(png_get_rowbytes(png, info)) + 1.0) * height;
    std::error_code ec;
    const std::uintmax_t file_size = std::filesystem::file_size(path, ec);
    if (!ec && raw > 1032.0 * static_cast<double>(file_size)) {
      png_destroy_read_struct(&png, &info, nullptr);
      fail(path, "truncated or corrupt PNG: its header's " + std::to_string(width) + " x " +
                     std::to_string(height) + " pixels cannot come from " +
                     std::to_string(file_size) + " bytes");
    }
  }
  const int color = png_get_color_type(png, info);
  const int depth = png_get_bit_depth(png, info);
  const bool trns = png_get_valid(png, info, PNG_INFO_tRNS) != 0;
  if (depth == 16) png_set_strip_16(png);
  if (depth < 8) png_set_packing(png);
  if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (trns) png_set_tRNS_to_alpha(png);
  // Grey with alpha becomes RGBA, as SDL_image (which map_server reads with) does.
  if ((color == PNG_COLOR_TYPE_GRAY_ALPHA) || (color == PNG_COLOR_TYPE_GRAY && trns)) {
    png_set_gray_to_rgb(png);
  }
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  img.width = static_cast<int>(png_get_image_width(png, info));
  img.height = static_cast<int>(png_get_image_height(png, info));
  img.channels = png_get_channels(png, info);
  img.has_alpha = img.channels == 4 || img.channels == 2;
  if (img.channels == 2) {  // cannot happen after gray_to_rgb; keep the layout promise anyway
    png_destroy_read_struct(&png, &info, nullptr);
    fail(path, "unsupported PNG layout (grey + alpha not expanded)");
  }
  const std::size_t stride = png_get_rowbytes(png, info);
  img.pixels.resize(stride * img.height);
  rows.resize(img.height);
  for (int r = 0; r < img.height; ++r) rows[r] = img.pixels.data() + stride * r;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return img;
}

RasterImage readImage(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open image file");
  char magic[8] = {0};
  in.read(magic, 8);
  if (in.gcount() >= 8 && png_sig_cmp(reinterpret_cast<png_const_bytep>(magic), 0, 8) == 0) {
    return readPng(path);
  }
  if (in.gcount() >= 2 && magic[0] == 'P' && (magic[1] == '5' || magic[1] == '2')) {
    return readPgm(path);
  }
  // Nothing read: a folder (which opens as an empty stream) or an empty file, not a format.
  std::error_code ec;
  if (in.gcount() == 0)
    fail(path, std::filesystem::is_directory(path, ec) ? "is a folder, not a file" : "empty file");
  fail(path, "unsupported image format (PGM P2/P5 and PNG are read)");
}

void writePgm(const std::string& path, const RasterImage& image) {
  if (image.channels != 1) fail(path, "writePgm needs a one-channel image");
  std::ofstream out(path, std::ios::binary);
  if (!out) fail(path, "cannot create file");
  out << "P5\n" << image.width << " " << image.height << "\n255\n";
  out.write(reinterpret_cast<const char*>(image.pixels.data()),
            static_cast<std::streamsize>(image.pixels.size()));
  out.close();  // flushes: a full disk shows here
  if (!out) fail(path, "write failed");
}

void writePng(const std::string& path, const RasterImage& image) {
  int color;
  switch (image.channels) {
    case 1:
      color = PNG_COLOR_TYPE_GRAY;
      break;
    case 3:
      color = PNG_COLOR_TYPE_RGB;
      break;
    case 4:
      color = PNG_COLOR_TYPE_RGB_ALPHA;
      break;
    default:
      fail(path, "writePng needs 1, 3 or 4 channels");
  }
  std::FILE* fp = std::fopen(path.c_str(), "wb");
  if (!fp) fail(path, "cannot create file");
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(fp, &std::fclose);
  PngErrorState state;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, pngError, pngWarning);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    fail(path, "PNG write failed: " + state.message);
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, image.width, image.height, 8, color, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  const std::size_t stride = static_cast<std::size_t>(image.width) * image.channels;
  for (int r = 0; r < image.height; ++r) {
    png_write_row(png, const_cast<png_bytep>(image.pixels.data() + stride * r));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(file.release()) != 0) fail(path, "write failed");  // flushes: a full disk
}

}  // namespace io
}  // namespace pdr_localization
