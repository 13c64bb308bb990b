#include "recordings/triad_merge.h"

#include <algorithm>

namespace pdr_driver {
namespace {

// The interpolation of mergeTriad and addTriad: `put` takes the other file's triad at each main
// stamp; `present` (may be null) is set to whether there was one.
template <typename Put>
void interpolateOnto(ReadResult& main, const ReadResult& other, const std::string& other_path,
                     Eigen::Vector3d ImuSample::*field, Put put, bool ImuSample::*present,
                     bool drop) {
  const std::vector<ImuSample>& o = other.samples;
  std::vector<double> dts;
  for (std::size_t k = 1; k < o.size(); ++k) dts.push_back(o[k].t - o[k - 1].t);
  double max_gap = 0.0;
  if (!dts.empty()) {
    std::nth_element(dts.begin(), dts.begin() + dts.size() / 2, dts.end());
    max_gap = 5.0 * dts[dts.size() / 2];
  }
  std::vector<ImuSample> kept;
  kept.reserve(main.samples.size());
  std::size_t outside = 0, in_gaps = 0, j = 0;
  for (ImuSample s : main.samples) {
    // j: the last sample at or before s.t.
    while (j + 1 < o.size() && o[j + 1].t <= s.t) ++j;
    bool ok = false;
    if (s.t < o.front().t || s.t > o.back().t) {
      ++outside;
    } else if (o[j].t == s.t) {
      put(s, o[j].*field);
      ok = true;
    } else if (o[j + 1].t - o[j].t <= max_gap) {
      const double w = (s.t - o[j].t) / (o[j + 1].t - o[j].t);
      put(s, (1.0 - w) * (o[j].*field) + w * (o[j + 1].*field));
      ok = true;
    } else {
      ++in_gaps;
    }
    if (present != nullptr) s.*present = ok;
    if (ok || !drop) kept.push_back(s);
  }
  const std::string what = drop ? " samples dropped" : " samples without it";
  if (outside > 0)
    main.notes.push_back(other_path + ": " + std::to_string(outside) + what +
                         " outside its time span");
  if (in_gaps > 0)
    main.notes.push_back(other_path + ": " + std::to_string(in_gaps) + what +
                         " in its gaps (longer than 5 median intervals)");
  main.samples.swap(kept);
}

}  // namespace

void mergeTriad(ReadResult& main, const ReadResult& other, const std::string& other_path,
                Eigen::Vector3d ImuSample::*field, bool ImuSample::*present, bool drop) {
  interpolateOnto(
      main, other, other_path, field,
      [field](ImuSample& s, const Eigen::Vector3d& v) { s.*field = v; }, present, drop);
}

void addTriad(ReadResult& main, const ReadResult& other, const std::string& other_path,
              Eigen::Vector3d ImuSample::*field) {
  interpolateOnto(
      main, other, other_path, field,
      [field](ImuSample& s, const Eigen::Vector3d& v) { s.*field += v; }, nullptr, true);
}

}  // namespace pdr_driver
