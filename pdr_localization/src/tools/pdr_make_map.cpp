// pdr_make_map: floor plan image(s) + scale -> map_server YAML/PGM or a multi-floor OctoMap.
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "pdr_driver/command_line.h"
#include "pdr_driver/output_folder.h"
#include "pdr_localization/io/map_io.h"

namespace {

const char* kUsage =
    "usage: pdr_make_map --image PLAN.png|.pgm [--image PLAN2 ...] --width-m W\n"
    "                    [--floor-height H ...] [--negate] [--occupied-thresh P]\n"
    "                    [--free-thresh P] [--origin X,Y] [--flatten-alpha]\n"
    "                    --out BUILDING.yaml|.bt|.ot\n"
    "\n"
    "A floor plan image (white = free, black = walls, map_server trinary rule) whose width spans "
    "W\n"
    "metres becomes a map. One image with a .yaml output writes BUILDING.yaml and BUILDING.pgm;\n"
    "with a .bt/.ot output the images are stacked bottom-up into an OctoMap, floor k being\n"
    "--floor-height H_k metres high (default 3.0 for every floor; give one per image or none).\n"
    "The folder of --out is created when it is not there (with its parents).\n"
    "Options:\n"
    "  --width-m W          width of the images in metres (> 0)\n"
    "  --negate             black = free (map_server negate: 1)\n"
    "  --occupied-thresh P  default 0.65, in [0, 1]\n"
    "  --free-thresh P      default 0.196, in [0, occupied-thresh]\n"
    "  --origin X,Y         world position of the lower-left corner [m], default 0,0\n"
    "  --flatten-alpha      composite transparent pixels over white first (a plan whose\n"
    "                       walkways are transparent black; without it they are read by their\n"
    "                       colour, as map_server does, and a note says so)\n";

bool endsWith(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace pdr_localization;
  std::vector<std::string> images;
  std::vector<double> heights;
  double width_m = 0.0;
  std::string out;
  MapMetadata meta;
  bool flatten_alpha = false;
  pdr_driver::CommandLine cli("pdr_make_map", argc, argv, kUsage);
  cli.repeatable({"--image", "--floor-height"});
  while (cli.next()) {
    if (cli.is("--image")) {
      images.push_back(cli.value());
    } else if (cli.is("--width-m")) {
      const std::string text = cli.value();
      width_m = cli.toNumber(text, "--width-m");
      if (!(width_m > 0.0)) cli.fail("--width-m must be > 0 m, got " + text);
    } else if (cli.is("--floor-height")) {
      heights.push_back(cli.number());
    } else if (cli.is("--out")) {
      out = cli.value();
    } else if (cli.is("--flatten-alpha")) {
      flatten_alpha = true;
    } else if (cli.is("--negate")) {
      meta.negate = true;
    } else if (cli.is("--occupied-thresh")) {
      meta.occupied_thresh = cli.number(0.0, 1.0);
    } else if (cli.is("--free-thresh")) {
      meta.free_thresh = cli.number(0.0, 1.0);
    } else if (cli.is("--origin")) {
      const std::vector<double> xy = cli.numbers(2);
      meta.origin_x = xy[0];
      meta.origin_y = xy[1];
    } else {
      cli.unknown();
    }
  }
  if (images.empty()) cli.fail("--image is required");
  if (out.empty()) cli.fail("--out is required");
  if (width_m == 0.0) cli.fail("--width-m is required");
  if (meta.free_thresh > meta.occupied_thresh) {
    cli.fail("--free-thresh must be in [0, occupied-thresh]");
  }
  const bool yaml = endsWith(out, ".yaml") || endsWith(out, ".yml");
  const bool octo = endsWith(out, ".bt") || endsWith(out, ".ot");
  if (!yaml && !octo) cli.fail("--out must end in .yaml, .yml, .bt or .ot");
  if (yaml && images.size() > 1) cli.fail("several images need an OctoMap output (.bt or .ot)");
  if (!heights.empty() && heights.size() != images.size()) {
    cli.fail("give one --floor-height per --image (" + std::to_string(images.size()) + " images, " +
             std::to_string(heights.size()) + " heights) or none");
  }
  for (double h : heights) {
    std::ostringstream v;
    v << h;
    if (!(h > 0.0)) cli.fail("--floor-height must be > 0 m, got " + v.str());
  }
  if (heights.empty()) heights.assign(images.size(), 3.0);
  // BUILDING.yaml writes BUILDING.pgm beside it: --image plan.pgm --out plan.yaml would write the
  // map over the plan it is made from.
  const std::string pgm = out.substr(0, out.find_last_of('.')) + ".pgm";
  cli.refuseOverwriting("--out", out, images);
  if (yaml) cli.refuseOverwriting("--out " + out + "'s image", pgm, images);
  try {
    std::vector<OccupancyGrid> floors;
    for (const auto& path : images) {
      RasterImage img = io::readImage(path);
      if (flatten_alpha) img = flattenAlpha(img);
      if (!floors.empty() &&
          (img.width != floors.front().width() || img.height != floors.front().height())) {
        throw io::MapError(path + ": size " + std::to_string(img.width) + " x " +
                           std::to_string(img.height) + " differs from the first image's");
      }
      meta.resolution = width_m / img.width;
      floors.push_back(occupancyFromImage(img, meta));
      // The PGM or octree written keeps no alpha, so a map loader's flatten_alpha cannot help
      // later: say it here.
      const std::string note =
          flatten_alpha ? "" : io::transparencyNote(img, floors.back(), "--flatten-alpha");
      if (!note.empty()) std::cerr << "pdr_make_map: " << path << ": " << note << "\n";
    }
    pdr_driver::createParentFolder(out);  // BUILDING.pgm goes beside it
    if (yaml) {
      io::writePgm(pgm, io::gridToImage(floors.front()));
      const std::size_t slash = pgm.find_last_of('/');
      meta.image = slash == std::string::npos ? pgm : pgm.substr(slash + 1);
      meta.mode = MapMode::kTrinary;
      io::writeMapYaml(out, meta);
      std::cout << "wrote " << out << " and " << pgm << ": " << floors.front().width() << " x "
                << floors.front().height() << " cells at " << meta.resolution << " m\n";
    } else {
      io::writeOctomapBuilding(out, floors, heights);
      std::cout << "wrote " << out << ": " << floors.size() << " floors of "
                << floors.front().width() << " x " << floors.front().height() << " cells at "
                << meta.resolution << " m\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "pdr_make_map: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
