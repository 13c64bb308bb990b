// map_server semantics: pixel rule, thresholds, negate, modes, alpha, row order, origin, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "fixtures.h"
#include "pdr_localization/io/map_io.h"

namespace pdr_localization {
namespace {

using testing::mapYaml;
using testing::TempDir;
using testing::writeTestPgm;
using testing::writeTestPng;
using testing::writeText;

// One row of grey pixels as a map with the standard thresholds.
OccupancyGrid greyRow(const TempDir& dir, const std::vector<int>& px, int negate,
                      const std::string& mode = "") {
  writeTestPgm(dir.file("row.pgm"), static_cast<int>(px.size()), 1, px);
  writeText(dir.file("row.yaml"), mapYaml("row.pgm", 0.5, "[0, 0, 0]", negate, 0.65, 0.196, mode));
  return io::loadMap(dir.file("row.yaml")).grid;
}

TEST(MapLoading, TrinaryThresholdsFollowMapServer) {
  TempDir dir;
  // p = (255 - x) / 255: 0 -> 1.0, 89 -> 0.651 (> 0.65), 90 -> 0.647, 205 -> 0.19608 (> 0.196, the
  // map_saver unknown grey), 206 -> 0.192, 254 -> 0.004, 255 -> 0.
  const OccupancyGrid g = greyRow(dir, {0, 89, 90, 205, 206, 254, 255}, 0);
  const std::vector<int> expected{100, 100, -1, -1, 0, 0, 0};
  ASSERT_EQ(g.width(), 7);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(g.at(i, 0), expected[i]) << "pixel " << i;
}

TEST(MapLoading, NegateSwapsBlackAndWhite) {
  TempDir dir;
  // negate: p = x / 255: 0 -> free, 255 -> occupied, 166 -> 0.651 occupied, 50 -> 0.196 unknown.
  const OccupancyGrid g = greyRow(dir, {0, 255, 166, 50, 49}, 1);
  const std::vector<int> expected{0, 100, 100, -1, 0};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(g.at(i, 0), expected[i]) << "pixel " << i;
}

TEST(MapLoading, ScaleModeInterpolatesBetweenThresholds) {
  TempDir dir;
  // x = 128: p = 0.49804, 1 + 98 (p - 0.196) / 0.454 = 66.198 -> 66; x = 150 -> 47.57 -> 47;
  // x = 100 -> 89.9 -> 89. Outside the thresholds as trinary.
  const OccupancyGrid g = greyRow(dir, {128, 150, 100, 0, 255}, 0, "scale");
  const std::vector<int> expected{66, 47, 89, 100, 0};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(g.at(i, 0), expected[i]) << "pixel " << i;
}

TEST(MapLoading, RawModeStoresTheValueAsASignedByte) {
  TempDir dir;
  const OccupancyGrid g = greyRow(dir, {0, 100, 127, 200, 255}, 0, "raw");
  const std::vector<int> expected{0, 100, 127, 200 - 256, -1};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(g.at(i, 0), expected[i]) << "pixel " << i;
  const OccupancyGrid n = greyRow(dir, {255, 155, 55}, 1, "raw");  // 255 - x: 0, 100, 200
  EXPECT_EQ(n.at(0, 0), 0);
  EXPECT_EQ(n.at(1, 0), 100);
  EXPECT_EQ(n.at(2, 0), 200 - 256);
}

TEST(MapLoading, AlphaIsAveragedInTrinaryAndMeansUnknownInScale) {
  TempDir dir;
  // RGBA pixels: white opaque, white transparent, grey 128 opaque, grey 128 transparent, black
  // transparent.
  const std::vector<unsigned char> px{255, 255, 255, 255, 255, 255, 255, 0, 128, 128,
                                      128, 255, 128, 128, 128, 0,   0,   0, 0,   0};
  writeTestPng(dir.file("a.png"), 5, 1, PNG_COLOR_TYPE_RGBA, px);
  writeText(dir.file("t.yaml"), mapYaml("a.png", 1.0, "[0, 0, 0]", 0, 0.65, 0.196, "trinary"));
  writeText(dir.file("s.yaml"), mapYaml("a.png", 1.0, "[0, 0, 0]", 0, 0.65, 0.196, "scale"));
  const OccupancyGrid t = io::loadMap(dir.file("t.yaml")).grid;
  // Trinary averages 4 channels: white transparent -> 191.25 -> p = 0.25 -> unknown;
  // grey 128 opaque -> 159.75 -> p = 0.374 -> unknown; grey transparent -> 96 -> p = 0.624
  // unknown; black transparent -> 0 -> occupied.
  EXPECT_EQ(t.at(0, 0), 0);
  EXPECT_EQ(t.at(1, 0), -1);
  EXPECT_EQ(t.at(2, 0), -1);
  EXPECT_EQ(t.at(3, 0), -1);
  EXPECT_EQ(t.at(4, 0), 100);
  const OccupancyGrid s = io::loadMap(dir.file("s.yaml")).grid;
  // Scale averages RGB only; thresholds first, then alpha == 0 -> unknown, else interpolate.
  EXPECT_EQ(s.at(0, 0), 0);
  EXPECT_EQ(s.at(1, 0), 0);
  EXPECT_EQ(s.at(2, 0), 66);
  EXPECT_EQ(s.at(3, 0), -1);
  EXPECT_EQ(s.at(4, 0), 100);
}

// A plan whose walkways are stored as transparent black (0, 0, 0, 0) loads as walls by
// map_server's rule: the loader says so, with the shares, unless the image is flattened.
TEST(MapLoading, MostlyTransparentImageIsNotedUnlessFlattened) {
  TempDir dir;
  // 4 pixels: 3 transparent black, 1 opaque white.
  const std::vector<unsigned char> px{0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 255, 255, 255, 255};
  writeTestPng(dir.file("a.png"), 4, 1, PNG_COLOR_TYPE_RGBA, px);
  writeText(dir.file("t.yaml"), mapYaml("a.png", 1.0, "[0, 0, 0]", 0, 0.65, 0.196, "trinary"));
  const io::LoadedMap plain = io::loadMap(dir.file("t.yaml"));
  ASSERT_EQ(plain.notes.size(), 1u);
  EXPECT_NE(plain.notes[0].find("a.png: 75.0 % of the image's pixels are fully transparent"),
            std::string::npos)
      << plain.notes[0];
  EXPECT_NE(plain.notes[0].find("(the grid is 75.0 % occupied)"), std::string::npos)
      << plain.notes[0];
  std::vector<std::string> notes;
  io::loadAnyMap(dir.file("t.yaml"), 0.0, 2.0, io::LoadOptions(), &notes);
  EXPECT_EQ(notes, plain.notes);

  io::LoadOptions flat;
  flat.flatten_alpha = true;
  const io::LoadedMap flattened = io::loadMap(dir.file("t.yaml"), flat);
  EXPECT_TRUE(flattened.notes.empty());
  for (int i = 0; i < 4; ++i) EXPECT_EQ(flattened.grid.at(i, 0), 0) << "pixel " << i;
  // An image without alpha has nothing to note.
  writeTestPgm(dir.file("g.pgm"), 2, 1, {0, 255});
  writeText(dir.file("g.yaml"), mapYaml("g.pgm", 1.0, "[0, 0, 0]", 0, 0.65, 0.196, ""));
  EXPECT_TRUE(io::loadMap(dir.file("g.yaml")).notes.empty());
}

TEST(MapLoading, ColourIsAveragedAndPaletteAndGreyAlphaAreExpanded) {
  TempDir dir;
  // RGB (255, 0, 0): mean 85 -> p = 0.667 -> occupied; (255, 255, 0): 170 -> p = 0.333 unknown.
  writeTestPng(dir.file("rgb.png"), 2, 1, PNG_COLOR_TYPE_RGB, {255, 0, 0, 255, 255, 0});
  writeText(dir.file("rgb.yaml"), mapYaml("rgb.png", 1.0, "[0, 0, 0]", 0, 0.65, 0.196));
  const OccupancyGrid rgb = io::loadMap(dir.file("rgb.yaml")).grid;
  EXPECT_EQ(rgb.at(0, 0), 100);
  EXPECT_EQ(rgb.at(1, 0), -1);
  // Palette: index 0 = white, 1 = black; the colours count, not the indices.
  writeTestPng(dir.file("pal.png"), 2, 1, PNG_COLOR_TYPE_PALETTE, {1, 0}, {255, 255, 255, 0, 0, 0});
  writeText(dir.file("pal.yaml"), mapYaml("pal.png", 1.0, "[0, 0, 0]", 0, 0.65, 0.196));
  const OccupancyGrid pal = io::loadMap(dir.file("pal.yaml")).grid;
  EXPECT_EQ(pal.at(0, 0), 100);
  EXPECT_EQ(pal.at(1, 0), 0);
  // Grey + alpha: expanded to RGBA (g, g, g, a); trinary white transparent -> unknown.
  writeTestPng(dir.file("ga.png"), 2, 1, PNG_COLOR_TYPE_GRAY_ALPHA, {255, 255, 255, 0});
  writeText(dir.file("ga.yaml"), mapYaml("ga.png", 1.0, "[0, 0, 0]", 0, 0.65, 0.196));
  const OccupancyGrid ga = io::loadMap(dir.file("ga.yaml")).grid;
  EXPECT_EQ(ga.at(0, 0), 0);
  EXPECT_EQ(ga.at(1, 0), -1);
  // Grey PNG = grey PGM.
  writeTestPng(dir.file("g.png"), 3, 1, PNG_COLOR_TYPE_GRAY, {0, 205, 255});
  writeText(dir.file("g.yaml"), mapYaml("g.png", 1.0, "[0, 0, 0]", 0, 0.65, 0.196));
  const OccupancyGrid g = io::loadMap(dir.file("g.yaml")).grid;
  EXPECT_EQ(g.at(0, 0), 100);
  EXPECT_EQ(g.at(1, 0), -1);
  EXPECT_EQ(g.at(2, 0), 0);
}

TEST(MapLoading, TopImageRowIsTheHighestGridRow) {
  TempDir dir;
  // 2 x 3 image: top row black, middle grey 205, bottom white.
  writeTestPgm(dir.file("m.pgm"), 2, 3, {0, 0, 205, 205, 255, 255});
  writeText(dir.file("m.yaml"), mapYaml("m.pgm", 0.25, "[-1.0, 2.0, 0.0]", 0, 0.65, 0.196));
  const io::LoadedMap m = io::loadMap(dir.file("m.yaml"));
  EXPECT_EQ(m.grid.width(), 2);
  EXPECT_EQ(m.grid.height(), 3);
  EXPECT_EQ(m.grid.at(1, 2), 100);
  EXPECT_EQ(m.grid.at(1, 1), -1);
  EXPECT_EQ(m.grid.at(1, 0), 0);
  EXPECT_EQ(m.grid.data()[0], 0);    // data row 0 = bottom, as OccupancyGrid
  EXPECT_EQ(m.grid.data()[5], 100);  // last = top right
  // Origin = lower-left corner of cell (0, 0).
  const Eigen::Vector2d c = m.grid.cellCenter(1, 2);
  EXPECT_DOUBLE_EQ(c.x(), -1.0 + 1.5 * 0.25);
  EXPECT_DOUBLE_EQ(c.y(), 2.0 + 2.5 * 0.25);
  EXPECT_EQ(m.grid.cellOf(Eigen::Vector2d(-0.76, 2.74)), Eigen::Vector2i(0, 2));
}

TEST(MapLoading, OriginYawRotatesTheGrid) {
  TempDir dir;
  writeTestPgm(dir.file("m.pgm"), 2, 1, {0, 255});
  writeText(dir.file("m.yaml"),
            mapYaml("m.pgm", 1.0, "[3.0, 4.0, 1.5707963267948966]", 0, 0.65, 0.196));
  const io::LoadedMap m = io::loadMap(dir.file("m.yaml"));
  EXPECT_DOUBLE_EQ(m.meta.origin_yaw, M_PI / 2);
  // Grid x runs along world +y: cell (1, 0) centre is (3 - 0.5, 4 + 1.5).
  const Eigen::Vector2d c = m.grid.cellCenter(1, 0);
  EXPECT_NEAR(c.x(), 2.5, 1e-12);
  EXPECT_NEAR(c.y(), 5.5, 1e-12);
  EXPECT_EQ(m.grid.cellOf(Eigen::Vector2d(2.9, 4.2)), Eigen::Vector2i(0, 0));
}

TEST(MapLoading, ImagePathIsRelativeToTheYamlOrAbsolute) {
  TempDir dir;
  ASSERT_EQ(system(("mkdir -p " + dir.file("sub/img")).c_str()), 0);
  writeTestPgm(dir.file("sub/img/m.pgm"), 1, 1, {0});
  writeText(dir.file("sub/rel.yaml"), mapYaml("img/m.pgm", 1.0, "[0, 0, 0]", 0, 0.65, 0.196));
  EXPECT_EQ(io::readMapYaml(dir.file("sub/rel.yaml")).image_path, dir.file("sub/img/m.pgm"));
  EXPECT_EQ(io::loadMap(dir.file("sub/rel.yaml")).grid.at(0, 0), 100);
  writeText(dir.file("abs.yaml"),
            mapYaml(dir.file("sub/img/m.pgm"), 1.0, "[0, 0, 0]", 0, 0.65, 0.196));
  EXPECT_EQ(io::loadMap(dir.file("abs.yaml")).grid.at(0, 0), 100);
}

TEST(MapLoading, PgmMaxvalIsScaledAndAsciiIsRead) {
  TempDir dir;
  writeTestPgm(dir.file("m15.pgm"), 2, 1, {0, 15}, 15);  // 15 -> 255
  const RasterImage a = io::readImage(dir.file("m15.pgm"));
  EXPECT_EQ(a.pixels[1], 255);
  writeTestPgm(dir.file("m16.pgm"), 2, 1, {65535, 32768}, 65535);  // 16-bit big-endian
  const RasterImage b = io::readImage(dir.file("m16.pgm"));
  EXPECT_EQ(b.pixels[0], 255);
  EXPECT_EQ(b.pixels[1], 127);  // 32768 * 255 / 65535 = 127.5 -> 127
  writeText(dir.file("a.pgm"), "P2\n# ascii\n3 1\n255\n0 128\n255\n");
  const RasterImage c = io::readImage(dir.file("a.pgm"));
  ASSERT_EQ(c.width, 3);
  EXPECT_EQ(c.pixels[1], 128);
  EXPECT_EQ(c.pixels[2], 255);
}

// The message of the MapError thrown by f(), or "" when none is thrown.
template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const io::MapError& e) {
    return e.what();
  }
  return "";
}

// CRC-32 of PNG chunks (ISO 3309, the PNG specification's sample code).
uint32_t pngCrc(const std::string& bytes) {
  uint32_t c = 0xffffffffu;
  for (const char ch : bytes) {
    c ^= static_cast<unsigned char>(ch);
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xedb88320u ^ (c >> 1) : c >> 1;
  }
  return c ^ 0xffffffffu;
}

// A PNG of signature, IHDR (w x h, 8-bit RGBA), an IDAT of a zlib header alone and IEND: a header
// without its pixels.
void writeHugePngHeader(const std::string& path, uint32_t w, uint32_t h) {
  const auto be32 = [](uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16),
                       static_cast<char>(v >> 8), static_cast<char>(v)};
  };
  const auto chunk = [&](const std::string& type, const std::string& data) {
    return be32(static_cast<uint32_t>(data.size())) + type + data + be32(pngCrc(type + data));
  };
  std::string ihdr = be32(w) + be32(h);
  ihdr += std::string{8, 6, 0, 0, 0};  // depth 8, RGBA, deflate, adaptive filter, no interlace
  std::ofstream(path, std::ios::binary)
      << std::string("\x89PNG\r\n\x1a\n", 8) << chunk("IHDR", ihdr) << chunk("IDAT", "\x78\x9c")
      << chunk("IEND", "");
}

TEST(MapLoading, ErrorsNameTheFileAndTheField) {
  TempDir dir;
  writeTestPgm(dir.file("m.pgm"), 1, 1, {0});
  const auto load = [&](const std::string& name) {
    return errorOf([&] { io::loadMap(dir.file(name)); });
  };
  EXPECT_NE(load("absent.yaml").find(dir.file("absent.yaml")), std::string::npos);

  writeText(dir.file("bad.yaml"), "image: [m.pgm\nresolution: 0.1\n");
  std::string e = load("bad.yaml");
  EXPECT_NE(e.find("bad.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("bad YAML"), std::string::npos) << e;

  writeText(
      dir.file("nores.yaml"),
      "image: m.pgm\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n");
  e = load("nores.yaml");
  EXPECT_NE(e.find("nores.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("'resolution' is missing"), std::string::npos) << e;

  writeText(dir.file("zero.yaml"), mapYaml("m.pgm", 0.0, "[0, 0, 0]", 0, 0.65, 0.196));
  e = load("zero.yaml");
  EXPECT_NE(e.find("zero.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("'resolution' must be > 0"), std::string::npos) << e;

  writeText(dir.file("noimg.yaml"), mapYaml("nothere.pgm", 0.1, "[0, 0, 0]", 0, 0.65, 0.196));
  e = load("noimg.yaml");
  EXPECT_NE(e.find("noimg.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("'image'"), std::string::npos) << e;
  EXPECT_NE(e.find("nothere.pgm"), std::string::npos) << e;

  writeText(dir.file("junk.png"), "\x89PNG\r\n\x1a\n this is not a png");
  writeText(dir.file("junk.yaml"), mapYaml("junk.png", 0.1, "[0, 0, 0]", 0, 0.65, 0.196));
  e = load("junk.yaml");
  EXPECT_NE(e.find("junk.png"), std::string::npos) << e;
  EXPECT_NE(e.find("unreadable PNG"), std::string::npos) << e;

  // A binary header token is quoted with its bytes escaped, not put raw on the terminal.
  writeText(dir.file("bin.pgm"), std::string("P5 \x01\xff\x1b[2J 1 255\n\x00", 17));
  e = errorOf([&] { io::readImage(dir.file("bin.pgm")); });
  EXPECT_EQ(e, dir.file("bin.pgm") +
                   ": PGM header: width '\\x01\\xff\\x1b[2J' is not an integer in [1, 1048576]");

  writeText(dir.file("txt.pgm"), "hello");
  writeText(dir.file("txt.yaml"), mapYaml("txt.pgm", 0.1, "[0, 0, 0]", 0, 0.65, 0.196));
  EXPECT_NE(load("txt.yaml").find("unsupported image format"), std::string::npos);
  // Nothing to read is said as such: an empty image file, or a folder named as the image.
  writeText(dir.file("empty.pgm"), "");
  e = errorOf([&] { io::readImage(dir.file("empty.pgm")); });
  EXPECT_EQ(e, dir.file("empty.pgm") + ": empty file");
  e = errorOf([&] { io::readImage(dir.path()); });
  EXPECT_EQ(e, dir.path() + ": is a folder, not a file");
  // A folder named like a map YAML (yaml-cpp's stream threw std::ios_base::failure, naming no
  // file, and pdr_offline took it for a bad argument).
  std::filesystem::create_directories(dir.file("folder.yaml"));
  EXPECT_EQ(load("folder.yaml"), dir.file("folder.yaml") + ": is a folder, not a map file");

  // A header promising far more pixels than the file holds (corrupt, or cut after the header)
  // is said so before anything is allocated: it asked for a terabyte (std::bad_alloc, naming no
  // file).
  writeText(dir.file("huge5.pgm"), "P5\n1000000 1000000\n255\n\x01\x02");
  EXPECT_EQ(errorOf([&] { io::readImage(dir.file("huge5.pgm")); }),
            dir.file("huge5.pgm") +
                ": truncated PGM data: 1000000 x 1000000 pixels need 1000000000000 bytes, got 2");
  writeText(dir.file("huge2.pgm"), "P2\n1000000 1000000\n255\n0 0 0\n");
  EXPECT_EQ(errorOf([&] { io::readImage(dir.file("huge2.pgm")); }),
            dir.file("huge2.pgm") +
                ": truncated PGM data: 1000000 x 1000000 pixels need at least 1999999999999 "
                "bytes, got 6");
  writeHugePngHeader(dir.file("huge.png"), 900000, 900000);
  e = errorOf([&] { io::readImage(dir.file("huge.png")); });
  EXPECT_NE(e.find(dir.file("huge.png") + ": truncated or corrupt PNG: its header's 900000 x "
                                          "900000 pixels cannot come from"),
            std::string::npos)
      << e;
  // A plan that compresses well is no such file: 4000 x 4000 white pixels load.
  writeTestPng(dir.file("white.png"), 4000, 4000, PNG_COLOR_TYPE_GRAY,
               std::vector<unsigned char>(4000 * 4000, 255));
  EXPECT_EQ(io::readImage(dir.file("white.png")).width, 4000);

  writeTestPgm(dir.file("short.pgm"), 4, 4, {0, 0});
  writeText(dir.file("short.yaml"), mapYaml("short.pgm", 0.1, "[0, 0, 0]", 0, 0.65, 0.196));
  EXPECT_NE(load("short.yaml").find("truncated PGM"), std::string::npos);

  writeText(dir.file("mode.yaml"), mapYaml("m.pgm", 0.1, "[0, 0, 0]", 0, 0.65, 0.196, "fancy"));
  EXPECT_NE(load("mode.yaml").find("'mode'"), std::string::npos);

  writeText(dir.file("origin.yaml"), mapYaml("m.pgm", 0.1, "[0, 0]", 0, 0.65, 0.196));
  EXPECT_NE(load("origin.yaml").find("'origin'"), std::string::npos);

  writeText(dir.file("neg.yaml"), mapYaml("m.pgm", 0.1, "[0, 0, 0]", 2, 0.65, 0.196));
  EXPECT_NE(load("neg.yaml").find("'negate'"), std::string::npos);

  writeText(dir.file("th.yaml"), mapYaml("m.pgm", 0.1, "[0, 0, 0]", 0, 0.3, 0.5));
  EXPECT_NE(load("th.yaml").find("'free_thresh'"), std::string::npos);

  writeText(dir.file("str.yaml"),
            "image: m.pgm\nresolution: fine\norigin: [0, 0, 0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.2\n");
  EXPECT_NE(load("str.yaml").find("'resolution' is not a number"), std::string::npos);

  // A repeated field: yaml-cpp answers with the first, the second would be ignored.
  writeText(dir.file("twice.yaml"),
            mapYaml("m.pgm", 0.1, "[0, 0, 0]", 0, 0.65, 0.196) + "resolution: 0.5\n");
  e = load("twice.yaml");
  EXPECT_NE(e.find(dir.file("twice.yaml") + ": field 'resolution' is given twice (again at line"),
            std::string::npos)
      << e;
}

TEST(MapLoading, WrittenMapReadsBackTheSame) {
  TempDir dir;
  GridInfo info;
  info.width = 3;
  info.height = 2;
  info.resolution = 0.5;
  info.origin_x = 1.0;
  OccupancyGrid g(info, OccupancyGrid::kFree);
  g.set(0, 1, OccupancyGrid::kOccupied);
  g.set(2, 0, OccupancyGrid::kUnknown);
  io::writePgm(dir.file("w.pgm"), io::gridToImage(g));
  MapMetadata meta;
  meta.image = "w.pgm";
  meta.resolution = 0.5;
  meta.origin_x = 1.0;
  io::writeMapYaml(dir.file("w.yaml"), meta);
  const io::LoadedMap back = io::loadMap(dir.file("w.yaml"));
  EXPECT_EQ(back.grid.data(), g.data());
  EXPECT_DOUBLE_EQ(back.grid.info().origin_x, 1.0);
}

// A full disk (/dev/full: every write fails with ENOSPC) shows when the file is flushed, not
// while the few bytes sit in the stream's buffer: each writer must report it, naming the file.
TEST(MapLoading, WritersReportAFullDisk) {
  if (!std::ifstream("/dev/full").good()) GTEST_SKIP() << "no /dev/full on this machine";
  GridInfo info;
  info.width = 3;
  info.height = 2;
  info.resolution = 0.5;
  const RasterImage image = io::gridToImage(OccupancyGrid(info, OccupancyGrid::kFree));
  auto errorOf = [](const std::function<void()>& write) -> std::string {
    try {
      write();
    } catch (const std::exception& e) {
      return e.what();
    }
    return "(no error)";
  };
  EXPECT_NE(errorOf([&] { io::writePgm("/dev/full", image); }).find("/dev/full"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { io::writePng("/dev/full", image); }).find("/dev/full"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { io::writeMapYaml("/dev/full", MapMetadata{}); }).find("/dev/full"),
            std::string::npos);
}

}  // namespace
}  // namespace pdr_localization
