// Test fixtures written at run time: a temporary folder, PGM and PNG files of given pixels.
#pragma once

#include <png.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace pdr_localization {
namespace testing {

class TempDir {
 public:
  TempDir() {
    char tmpl[] = "/tmp/pdr_localization_test_XXXXXX";
    const char* d = mkdtemp(tmpl);
    path_ = d ? d : "/tmp";
  }
  ~TempDir() {
    const std::string cmd = "rm -rf '" + path_ + "'";
    if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "cannot remove %s\n", path_.c_str());
  }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

inline void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

// Binary PGM (P5), rows top to bottom.
inline void writeTestPgm(const std::string& path, int w, int h, const std::vector<int>& px,
                         int maxval = 255) {
  std::ofstream out(path, std::ios::binary);
  out << "P5\n# test fixture\n" << w << " " << h << "\n" << maxval << "\n";
  for (int v : px) {
    if (maxval > 255) out.put(static_cast<char>(v >> 8));
    out.put(static_cast<char>(v & 0xff));
  }
}

// PNG of the given libpng colour type (GRAY, GRAY_ALPHA, RGB, RGBA, or PALETTE with `palette`
// holding RGB triples), 8 bits, rows top to bottom, interleaved samples.
inline void writeTestPng(const std::string& path, int w, int h, int color_type,
                         const std::vector<unsigned char>& samples,
                         const std::vector<unsigned char>& palette = {}) {
  FILE* fp = std::fopen(path.c_str(), "wb");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, fp);
  png_set_IHDR(png, info, w, h, 8, color_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  std::vector<png_color> pal;
  for (std::size_t k = 0; k + 2 < palette.size(); k += 3) {
    pal.push_back(png_color{palette[k], palette[k + 1], palette[k + 2]});
  }
  if (color_type == PNG_COLOR_TYPE_PALETTE) {
    png_set_PLTE(png, info, pal.data(), static_cast<int>(pal.size()));
  }
  png_write_info(png, info);
  const int channels = samples.size() / (static_cast<std::size_t>(w) * h);
  for (int r = 0; r < h; ++r) {
    png_write_row(png, const_cast<png_bytep>(samples.data() + r * w * channels));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(fp);
}

inline std::string mapYaml(const std::string& image, double res, const std::string& origin,
                           int negate, double occ, double free, const std::string& mode = "") {
  std::string s = "image: " + image + "\nresolution: " + std::to_string(res) +
                  "\norigin: " + origin + "\nnegate: " + std::to_string(negate) +
                  "\noccupied_thresh: " + std::to_string(occ) +
                  "\nfree_thresh: " + std::to_string(free) + "\n";
  if (!mode.empty()) s += "mode: " + mode + "\n";
  return s;
}

}  // namespace testing
}  // namespace pdr_localization
