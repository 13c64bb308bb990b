#include "pdr_launch/reference_points.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "pdr_driver/printable_text.h"

namespace pdr_launch {
namespace {

std::string trimLower(std::string s) {
  const auto b = s.find_first_not_of(" \t\r\"");
  const auto e = s.find_last_not_of(" \t\r\"");
  s = b == std::string::npos ? "" : s.substr(b, e - b + 1);
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string f; std::getline(in, f, ',');) out.push_back(trimLower(f));
  return out;
}

}  // namespace

std::vector<ReferencePoint> readReferencePoints(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::error_code ec;  // a folder opens as an empty stream, which would read as an empty file
  if (std::filesystem::is_directory(path, ec))
    throw std::runtime_error(path + ": is a folder, not a file");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty (expected a header)");
  if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a "CSV UTF-8" export's mark
  const std::vector<std::string> header = fields(line);
  for (std::size_t k = 0; k < header.size(); ++k) {
    if (std::find(header.begin(), header.begin() + k, header[k]) != header.begin() + k)
      throw std::runtime_error(path + ":1: column '" +
                               pdr_driver::printable(header[k], pdr_driver::kQuotedBytes) +
                               "' appears twice");
  }
  std::size_t col[3];
  const char* names[3] = {"t", "x", "y"};
  for (int k = 0; k < 3; ++k) {
    const auto it = std::find(header.begin(), header.end(), names[k]);
    if (it == header.end())
      throw std::runtime_error(path + ":1: the header has no column '" + names[k] +
                               "' (needs t, x, y)");
    col[k] = static_cast<std::size_t>(it - header.begin());
  }
  std::vector<ReferencePoint> out;
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    if (trimLower(line).empty()) continue;
    const std::vector<std::string> f = fields(line);
    if (f.size() != header.size())
      throw std::runtime_error(path + ":" + std::to_string(n) + ": expected " +
                               std::to_string(header.size()) + " fields as in the header, got " +
                               std::to_string(f.size()));
    double v[3];
    for (int k = 0; k < 3; ++k) {
      char* end = nullptr;
      errno = 0;
      const std::string& s = f[col[k]];
      v[k] = std::strtod(s.c_str(), &end);
      if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v[k]))
        throw std::runtime_error(path + ":" + std::to_string(n) + ": column " + names[k] + ": '" +
                                 pdr_driver::printable(s, pdr_driver::kQuotedBytes) +
                                 "' is not a finite number");
    }
    if (!out.empty() && v[0] < out.back().t)
      throw std::runtime_error(path + ":" + std::to_string(n) + ": t goes backwards");
    out.push_back({v[0], Eigen::Vector2d(v[1], v[2])});
  }
  if (out.empty()) throw std::runtime_error(path + ": no rows below the header");
  return out;
}

ReferenceComparison compareWithReference(const std::vector<pdr_localization::TrackPoint>& track,
                                         const std::vector<ReferencePoint>& reference) {
  ReferenceComparison c;
  if (track.empty()) {
    c.before_track = reference.size();
    return c;
  }
  std::vector<double> errors;
  for (const ReferencePoint& r : reference) {
    if (r.t < track.front().t) {
      ++c.before_track;
      continue;
    }
    if (r.t > track.back().t) ++c.after_track;
    const Eigen::Vector2d est = pdr_localization::interpolateTrack(track, r.t);
    const double e = (est - r.p).norm();
    c.errors.push_back({r, est, e});
    errors.push_back(e);
  }
  if (!errors.empty()) {
    c.median = pdr_localization::percentile(errors, 0.5);
    c.p90 = pdr_localization::percentile(errors, 0.9);
    c.max = *std::max_element(errors.begin(), errors.end());
  }
  return c;
}

}  // namespace pdr_launch
