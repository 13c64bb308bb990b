// OctoMap buildings: floors written, sliced back; pdr_make_map end to end.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include "fixtures.h"
#include "pdr_localization/io/map_io.h"
#include "synthetic_maps.h"

namespace pdr_localization {
namespace {

using testing::TempDir;

OccupancyGrid floorPlan(int variant) {
  // 4 x 3 m at 0.25 m: walls around, an inner wall that differs per floor, one unknown cell.
  OccupancyGrid g = testing::rectangles(4.0, 3.0, 0.25, {{0.25, 0.25, 3.75, 2.75}});
  for (int j = 1; j < 8; ++j) g.set(4 + 6 * variant, j, OccupancyGrid::kOccupied);
  g.set(2, 9, OccupancyGrid::kUnknown);
  return g;
}

void expectSameCells(const OccupancyGrid& got, const OccupancyGrid& want) {
  ASSERT_EQ(got.width(), want.width());
  ASSERT_EQ(got.height(), want.height());
  EXPECT_NEAR(got.resolution(), want.resolution(), 1e-9);
  EXPECT_NEAR(got.info().origin_x, want.info().origin_x, 1e-9);
  EXPECT_NEAR(got.info().origin_y, want.info().origin_y, 1e-9);
  int mismatches = 0;
  for (int j = 0; j < want.height(); ++j) {
    for (int i = 0; i < want.width(); ++i) mismatches += got.at(i, j) != want.at(i, j);
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(OctomapIo, TwoFloorsRoundTripThroughBtAndOt) {
  TempDir dir;
  const std::vector<OccupancyGrid> floors{floorPlan(0), floorPlan(1)};
  for (const std::string ext : {".bt", ".ot"}) {
    const std::string path = dir.file("building" + ext);
    io::writeOctomapBuilding(path, floors, {2.5, 3.0});
    expectSameCells(io::sliceOctomap(path, 0.0, 2.5), floors[0]);
    expectSameCells(io::sliceOctomap(path, 2.5, 5.5), floors[1]);
    expectSameCells(io::loadAnyMap(path, 2.5, 5.5), floors[1]);
    // A slab straddling both floors sees both floors' walls.
    const OccupancyGrid both = io::sliceOctomap(path, 1.0, 3.0);
    EXPECT_EQ(both.at(4, 3), OccupancyGrid::kOccupied);
    EXPECT_EQ(both.at(10, 3), OccupancyGrid::kOccupied);
  }
}

TEST(OctomapIo, ErrorsNameTheFile) {
  TempDir dir;
  const std::string path = dir.file("b.bt");
  io::writeOctomapBuilding(path, {floorPlan(0)}, {2.5});
  try {
    io::sliceOctomap(path, 10.0, 12.0);
    FAIL() << "no error for an empty slab";
  } catch (const io::MapError& e) {
    EXPECT_NE(std::string(e.what()).find("no voxel between"), std::string::npos) << e.what();
  }
  EXPECT_THROW(io::sliceOctomap(path, 2.0, 1.0), io::MapError);
  EXPECT_THROW(io::sliceOctomap(dir.file("absent.bt"), 0.0, 1.0), io::MapError);
  testing::writeText(dir.file("junk.bt"), "not an octree");
  EXPECT_THROW(io::sliceOctomap(dir.file("junk.bt"), 0.0, 1.0), io::MapError);
  EXPECT_THROW(io::writeOctomapBuilding(path, {floorPlan(0)}, {2.5, 3.0}), io::MapError);
  // Beyond OctoMap's 16-bit keys (+-32768 voxels, 8192 m at 0.25 m) updateNode dropped the voxels
  // without a word: a plan 10 km east wrote an empty map, a floor 10 km high looped over layers
  // it then dropped. Refused naming the file and the extent.
  GridInfo east = floorPlan(0).info();
  east.origin_x = 1e4;
  const auto writeError = [&](const std::vector<OccupancyGrid>& floors, double height) {
    try {
      io::writeOctomapBuilding(path, floors, {height});
    } catch (const io::MapError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(writeError({OccupancyGrid(east, OccupancyGrid::kOccupied)}, 2.5),
            path +
                ": the building (x 10000 to 10004 m, y 0 to 3 m, z 0 to 2.5 m) does not fit in "
                "an OctoMap at 0.25 m resolution (32768 voxels either side of 0, +-8192 m)");
  EXPECT_NE(writeError({floorPlan(0)}, 1e4).find("z 0 to 10000 m) does not fit"),
            std::string::npos);
  // A tree whose extent dwarfs any floor (two voxels 6 km apart at 0.1 m: 60 001 cells a side)
  // is refused before the slice is allocated (it took gigabytes and minutes), naming the size.
  {
    octomap::OcTree far(0.1);
    far.updateNode(octomap::point3d(-3000.0f, -3000.0f, 0.5f), true);
    far.updateNode(octomap::point3d(3000.0f, 3000.0f, 0.5f), true);
    const std::string far_path = dir.file("far.bt");
    ASSERT_TRUE(far.writeBinary(far_path));
    try {
      io::sliceOctomap(far_path, 0.0, 1.0);
      ADD_FAILURE() << "no error for a 60 001 x 60 001 cell slice";
    } catch (const io::MapError& e) {
      EXPECT_EQ(std::string(e.what()),
                far_path +
                    ": the floor slice would be 60001 x 60001 cells (6000.1 x 6000.1 m at 0.1 m), "
                    "more than 2^30: is the tree's extent a building's?");
    }
  }
  // A folder named like a map: our wording (it opens as a stream; octomap's reader complained
  // in its own words on stderr and we said "unreadable").
  for (const char* name : {"folder.bt", "folder.ot"}) {
    const std::string folder = dir.file(name);
    ASSERT_EQ(::mkdir(folder.c_str(), 0700), 0) << folder;
    try {
      io::sliceOctomap(folder, 0.0, 1.0);
      ADD_FAILURE() << "no error for the folder " << folder;
    } catch (const io::MapError& e) {
      EXPECT_EQ(std::string(e.what()), folder + ": is a folder, not an OctoMap file");
    }
    ::rmdir(folder.c_str());
  }
}

int run(const std::string& args) {
  const int status = std::system((std::string(PDR_MAKE_MAP_EXE) + " " + args).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(MakeMapTool, ImageBecomesAYamlMapAndStacksIntoAnOctomap) {
  TempDir dir;
  // 8 x 4 px plan: black border, white inside; 4 m wide -> 0.5 m per pixel.
  std::vector<int> px(32, 255);
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 8; ++c) {
      if (r == 0 || r == 3 || c == 0 || c == 7) px[r * 8 + c] = 0;
    }
  }
  testing::writeTestPgm(dir.file("plan.pgm"), 8, 4, px);
  px[1 * 8 + 3] = 0;  // upper floor: one more wall pixel at image row 1 -> grid row 2
  testing::writeTestPgm(dir.file("plan2.pgm"), 8, 4, px);
  ASSERT_EQ(run("--image " + dir.file("plan.pgm") + " --width-m 4 --out " + dir.file("b.yaml") +
                " > /dev/null"),
            0);
  const io::LoadedMap m = io::loadMap(dir.file("b.yaml"));
  EXPECT_DOUBLE_EQ(m.grid.resolution(), 0.5);
  EXPECT_EQ(m.grid.at(0, 0), OccupancyGrid::kOccupied);
  EXPECT_EQ(m.grid.at(3, 2), OccupancyGrid::kFree);
  ASSERT_EQ(run("--image " + dir.file("plan.pgm") + " --image " + dir.file("plan2.pgm") +
                " --width-m 4 --floor-height 2.5 --floor-height 3 --out " + dir.file("b.bt") +
                " > /dev/null"),
            0);
  EXPECT_EQ(io::sliceOctomap(dir.file("b.bt"), 0.0, 2.5).at(3, 2), OccupancyGrid::kFree);
  EXPECT_EQ(io::sliceOctomap(dir.file("b.bt"), 2.5, 5.5).at(3, 2), OccupancyGrid::kOccupied);
  // Bad arguments exit 2; an unreadable image exits 1.
  EXPECT_EQ(run("--width-m 4 --out x.yaml 2> /dev/null"), 2);
  EXPECT_EQ(run("--image a.png --width-m 0 --out x.yaml 2> /dev/null"), 2);
  EXPECT_EQ(run("--image a.png --image b.png --width-m 3 --out x.yaml 2> /dev/null"), 2);
  // A single-valued option given twice is refused (--image and --floor-height repeat); a bad
  // height is named with its value.
  EXPECT_EQ(run("--image a.png --width-m 3 --width-m 4 --out x.yaml 2> /dev/null"), 2);
  EXPECT_EQ(run("--image a.png --image b.png --floor-height 3 --floor-height -2.5 --width-m 3 "
                "--out x.bt 2> " +
                dir.file("err.txt")),
            2);
  std::ifstream err(dir.file("err.txt"));
  std::string line;
  std::getline(err, line);
  EXPECT_EQ(line, "pdr_make_map: --floor-height must be > 0 m, got -2.5 (see --help)");
  // The width is named as typed, and a missing width is said to be missing.
  const auto firstErrorLine = [&](const std::string& args) {
    EXPECT_EQ(run(args + " 2> " + dir.file("err.txt")), 2) << args;
    std::ifstream in(dir.file("err.txt"));
    std::string first;
    std::getline(in, first);
    return first;
  };
  EXPECT_EQ(firstErrorLine("--image a.png --width-m -0.50 --out x.yaml"),
            "pdr_make_map: --width-m must be > 0 m, got -0.50 (see --help)");
  EXPECT_EQ(firstErrorLine("--image a.png --out x.yaml"),
            "pdr_make_map: --width-m is required (see --help)");
  EXPECT_EQ(run("--image " + dir.file("absent.png") + " --width-m 3 --out " + dir.file("x.yaml") +
                " 2> /dev/null"),
            1);
  EXPECT_EQ(run("--help > /dev/null"), 0);
}

// A plan whose walkways are transparent black (0,0,0,0), as site 1's floor image: map_server's
// rule reads them as walls, and the PGM written keeps no alpha for a loader's flatten_alpha to
// undo. make-map said nothing (the walls in the map and not a word); now it notes it, naming
// --flatten-alpha, which composites them over white first.
TEST(MakeMapTool, TransparentWalkwaysAreNotedOrFlattened) {
  TempDir dir;
  RasterImage plan;  // 10 x 10: an opaque black border, the inside transparent black
  plan.width = plan.height = 10;
  plan.channels = 4;
  plan.has_alpha = true;
  plan.pixels.assign(10 * 10 * 4, 0);
  for (int r = 0; r < 10; ++r) {
    for (int c = 0; c < 10; ++c) {
      if (r == 0 || r == 9 || c == 0 || c == 9) plan.pixels[(r * 10 + c) * 4 + 3] = 255;
    }
  }
  io::writePng(dir.file("plan.png"), plan);
  const auto stderrOf = [&](const std::string& extra, const std::string& out) {
    EXPECT_EQ(run("--image " + dir.file("plan.png") + " --width-m 5 " + extra + " --out " +
                  dir.file(out) + " > /dev/null 2> " + dir.file("err.txt")),
              0);
    std::ifstream in(dir.file("err.txt"));
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string plain = stderrOf("", "plain.yaml");
  EXPECT_NE(plain.find("pdr_make_map: " + dir.file("plan.png") +
                       ": 64.0 % of the image's pixels are fully transparent"),
            std::string::npos)
      << plain;
  EXPECT_NE(plain.find("(the grid is 100.0 % occupied)"), std::string::npos) << plain;
  EXPECT_NE(plain.find("composite them over white (--flatten-alpha)"), std::string::npos) << plain;
  EXPECT_EQ(io::loadMap(dir.file("plain.yaml")).grid.at(5, 5), OccupancyGrid::kOccupied);
  EXPECT_EQ(stderrOf("--flatten-alpha", "flat.yaml"), "");
  const io::LoadedMap flat = io::loadMap(dir.file("flat.yaml"));
  EXPECT_EQ(flat.grid.at(5, 5), OccupancyGrid::kFree);
  EXPECT_EQ(flat.grid.at(0, 0), OccupancyGrid::kOccupied);
  EXPECT_TRUE(flat.notes.empty());
  // The same for an OctoMap's floors.
  EXPECT_NE(stderrOf("", "b.bt").find("fully transparent"), std::string::npos);
  // (octomap's writer prints " done." on stderr of its own)
  EXPECT_EQ(stderrOf("--flatten-alpha", "flat.bt").find("transparent"), std::string::npos);
  EXPECT_EQ(io::sliceOctomap(dir.file("flat.bt"), 0.0, 2.0).at(5, 5), OccupancyGrid::kFree);
}

// --out in a folder that is not there: make-map said "BUILDING.pgm: cannot create file" (exit
// 1); it creates the folder with its parents, as ./pdr offline --out DIR does, and names a
// folder it cannot create.
TEST(MakeMapTool, TheOutputsFolderIsCreated) {
  TempDir dir;
  testing::writeTestPgm(dir.file("plan.pgm"), 2, 1, {0, 255});
  for (const char* out : {"new/dir/building.yaml", "other/new/building.bt"}) {
    EXPECT_EQ(run("--image " + dir.file("plan.pgm") + " --width-m 2 --out " + dir.file(out) +
                  " > /dev/null 2>&1"),
              0)
        << out;
  }
  const io::LoadedMap m = io::loadMap(dir.file("new/dir/building.yaml"));
  EXPECT_EQ(m.grid.at(0, 0), OccupancyGrid::kOccupied);
  EXPECT_EQ(m.grid.at(1, 0), OccupancyGrid::kFree);
  std::ifstream pgm(dir.file("new/dir/building.pgm"));
  EXPECT_TRUE(pgm.good());
  EXPECT_EQ(io::sliceOctomap(dir.file("other/new/building.bt"), 0.0, 3.0).at(1, 0),
            OccupancyGrid::kFree);
  // A part of the folder is a file: the folder named, exit 1.
  std::ofstream(dir.file("file")) << "x";
  EXPECT_EQ(run("--image " + dir.file("plan.pgm") + " --width-m 2 --out " +
                dir.file("file/sub/building.yaml") + " 2> " + dir.file("err.txt")),
            1);
  std::ifstream err(dir.file("err.txt"));
  std::string line;
  std::getline(err, line);
  EXPECT_EQ(line, "pdr_make_map: " + dir.file("file/sub") + ": cannot create the folder (Not a " +
                      "directory)");
}

// --image plan.pgm --out plan.yaml wrote plan.pgm, the map's image, over the plan it was made
// from (its grey levels lost). Refused, the plan untouched.
TEST(MakeMapTool, AnOutputOverAnImageIsRefused) {
  TempDir dir;
  testing::writeTestPgm(dir.file("plan.pgm"), 2, 1, {0, 128});
  const auto text = [&] {
    std::ifstream in(dir.file("plan.pgm"), std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string before = text();
  EXPECT_EQ(run("--image " + dir.file("plan.pgm") + " --width-m 2 --out " + dir.file("plan.yaml") +
                " 2> " + dir.file("err.txt")),
            2);
  std::ifstream err(dir.file("err.txt"));
  std::string line;
  std::getline(err, line);
  EXPECT_EQ(line, "pdr_make_map: --out " + dir.file("plan.yaml") + "'s image '" +
                      dir.file("plan.pgm") + "' would overwrite the input '" +
                      dir.file("plan.pgm") + "' (see --help)");
  EXPECT_EQ(text(), before);
  EXPECT_EQ(run("--image " + dir.file("plan.pgm") + " --width-m 2 --out " + dir.file("map.yaml") +
                " > /dev/null"),
            0);
}

}  // namespace
}  // namespace pdr_localization
