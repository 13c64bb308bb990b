#include "site1_field_maps.h"

#include <Eigen/Core>
#include <algorithm>
#include <cstdio>
#include <map>
#include <random>
#include <utility>

namespace pdr_localization {

void printFieldDirectionMap(const std::vector<Site1Walk>& jobs, double cell) {
  // Each walk's steps at their surveyed positions (waypoints interpolated in time), the map
  // yaw of the field there (mag_yaw + the walk's oracle rotation).
  struct Obs {
    std::size_t walk;
    double x, y, yaw, mag_yaw;
  };
  std::vector<Obs> obs;
  std::vector<double> rots(jobs.size());
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    double rot = 0.0;
    oracleDeadReckoningErrors(jobs[j].steps, jobs[j].wps, &rot);
    rots[j] = rot;
    std::vector<TrackPoint> wt;
    for (const auto& w : jobs[j].wps) wt.push_back({w.t, w.x, w.y});
    for (const auto& st : jobs[j].steps) {
      if (!std::isfinite(st.mag_yaw) || st.t < wt.front().t || st.t > wt.back().t) continue;
      const Eigen::Vector2d p = interpolateTrack(wt, st.t);
      obs.push_back({j, p.x(), p.y(), st.mag_yaw + rot, st.mag_yaw});
    }
  }
  std::vector<double> err_const, err_map;
  long covered = 0, total = 0;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    std::map<std::pair<long, long>, Eigen::Vector2d> cells;
    double nx = 0, ny = 0;
    for (const Obs& o : obs) {
      if (o.walk == i) continue;
      const auto key =
          std::make_pair(std::lround(std::floor(o.x / cell)), std::lround(std::floor(o.y / cell)));
      auto it = cells.emplace(key, Eigen::Vector2d::Zero()).first;
      it->second += Eigen::Vector2d(std::cos(o.yaw), std::sin(o.yaw));
      nx += std::cos(o.yaw);
      ny += std::sin(o.yaw);
    }
    const double north = std::atan2(ny, nx);
    double cx = 0, cy = 0, mx = 0, my = 0;
    for (const Obs& o : obs) {
      if (o.walk != i) continue;
      ++total;
      cx += std::cos(north - o.mag_yaw);
      cy += std::sin(north - o.mag_yaw);
      const auto it =
          cells.find({std::lround(std::floor(o.x / cell)), std::lround(std::floor(o.y / cell))});
      double local = north;
      if (it != cells.end() && it->second.norm() > 2.0) {
        local = std::atan2(it->second.y(), it->second.x());
        ++covered;
      }
      mx += std::cos(local - o.mag_yaw);
      my += std::sin(local - o.mag_yaw);
    }
    err_const.push_back(std::abs(wrapAngle(std::atan2(cy, cx) - rots[i])) * 180 / M_PI);
    err_map.push_back(std::abs(wrapAngle(std::atan2(my, mx) - rots[i])) * 180 / M_PI);
  }
  std::printf(
      "field map %.1f m: offset error from the walk's field, constant north median %.1f p90 "
      "%.1f deg; "
      "field map median %.1f p90 %.1f deg; %ld of %ld steps in covered cells\n",
      cell, percentile(err_const, 0.5), percentile(err_const, 0.9), percentile(err_map, 0.5),
      percentile(err_map, 0.9), covered, total);
}

void printFieldNormMap(const std::vector<Site1Walk>& jobs, double cell, unsigned seed) {
  // Each walk's field magnitude |B| and vertical part B_z at the end of each step, at the
  // step's surveyed position (waypoints interpolated in time). The map of a cell is the mean
  // over the OTHER walks of each walk's mean in the cell (at least two walks). Does the map
  // tell positions apart: (1) the residual at the surveyed position against one displaced by
  // D m; (2) the walk's surveyed positions rotated about its start by A degrees (the heading
  // error the filter must decide), each hypothesis with its own median offset removed (the
  // phone's bias), scored by the mean clipped Gaussian log-likelihood (sigma 3 uT) over the
  // steps mapped under every hypothesis.
  using Key = std::pair<long, long>;
  const auto key = [&](double x, double y) {
    return Key{std::lround(std::floor(x / cell)), std::lround(std::floor(y / cell))};
  };
  struct Obs {
    double x, y, b, bz;
  };
  std::vector<std::vector<Obs>> walk_obs(jobs.size());
  struct Cell {
    int walks = 0;
    double b = 0, bz = 0;
  };
  std::vector<std::map<Key, Cell>> walk_cells(jobs.size());
  std::map<Key, Cell> all_cells;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    std::vector<TrackPoint> wt;
    for (const auto& w : jobs[j].wps) wt.push_back({w.t, w.x, w.y});
    std::map<Key, std::pair<int, Eigen::Vector2d>> sums;
    for (std::size_t k = 0; k < jobs[j].steps.size(); ++k) {
      const double t = jobs[j].steps[k].t, n = jobs[j].norm[k], d = jobs[j].dip[k];
      if (!std::isfinite(n) || t < wt.front().t || t > wt.back().t) continue;
      const Eigen::Vector2d p = interpolateTrack(wt, t);
      const Obs o{p.x(), p.y(), 1e6 * n, -1e6 * n * std::sin(d)};
      walk_obs[j].push_back(o);
      auto& s = sums.try_emplace(key(o.x, o.y), 0, Eigen::Vector2d::Zero()).first->second;
      ++s.first;
      s.second += Eigen::Vector2d(o.b, o.bz);
    }
    for (const auto& [k, s] : sums) {
      Cell c{1, s.second.x() / s.first, s.second.y() / s.first};
      walk_cells[j][k] = c;
      Cell& a = all_cells[k];
      ++a.walks;
      a.b += c.b;
      a.bz += c.bz;
    }
  }
  // The map without walk j at (x, y); false where fewer than two other walks were there.
  const auto looMap = [&](std::size_t j, double x, double y, Eigen::Vector2d* v) {
    const Key k = key(x, y);
    const auto it = all_cells.find(k);
    if (it == all_cells.end()) return false;
    Cell c = it->second;
    const auto own = walk_cells[j].find(k);
    if (own != walk_cells[j].end()) {
      --c.walks;
      c.b -= own->second.b;
      c.bz -= own->second.bz;
    }
    if (c.walks < 2) return false;
    *v = Eigen::Vector2d(c.b, c.bz) / c.walks;
    return true;
  };
  const double kDisplacements[] = {0.0, 3.0, 6.0, 12.0};
  std::vector<double> resid[4][2];  // [displacement][|B|, B_z], walk's median offset removed
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> dir(-M_PI, M_PI);
  const double kAngles[] = {0.0, 5.0, -5.0, 10.0, -10.0, 20.0, -20.0};
  // [5, 10, 20 deg][|B|, B_z]: comparisons where the surveyed positions fit better / worse (the
  // rest are ties: the rotated steps in the same cells).
  int wins[3][2] = {}, losses[3][2] = {};
  int compared = 0;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    const auto& obs = walk_obs[j];
    if (obs.size() < 5) continue;
    for (int d = 0; d < 4; ++d) {
      std::vector<Eigen::Vector2d> r;
      for (const Obs& o : obs) {
        const double a = dir(rng);
        Eigen::Vector2d m;
        if (looMap(j, o.x + kDisplacements[d] * std::cos(a), o.y + kDisplacements[d] * std::sin(a),
                   &m))
          r.push_back(Eigen::Vector2d(o.b, o.bz) - m);
      }
      if (r.size() < 5) continue;
      for (int f = 0; f < 2; ++f) {
        std::vector<double> v;
        for (const auto& x : r) v.push_back(x[f]);
        const double off = percentile(v, 0.5);
        for (double x : v) resid[d][f].push_back(std::abs(x - off));
      }
    }
    // Rotations about the walk's start: the steps mapped under all of them.
    const double x0 = obs.front().x, y0 = obs.front().y;
    std::vector<std::vector<Eigen::Vector2d>> res(7);
    for (const Obs& o : obs) {
      std::vector<Eigen::Vector2d> per;
      for (double deg : kAngles) {
        const double a = deg * M_PI / 180, dx = o.x - x0, dy = o.y - y0;
        Eigen::Vector2d m;
        if (!looMap(j, x0 + std::cos(a) * dx - std::sin(a) * dy,
                    y0 + std::sin(a) * dx + std::cos(a) * dy, &m))
          break;
        per.push_back(Eigen::Vector2d(o.b, o.bz) - m);
      }
      if (per.size() != 7) continue;
      for (int h = 0; h < 7; ++h) res[h].push_back(per[h]);
    }
    if (res[0].size() < 5) continue;
    ++compared;
    for (int f = 0; f < 2; ++f) {
      double ll[7];
      for (int h = 0; h < 7; ++h) {
        std::vector<double> v;
        for (const auto& x : res[h]) v.push_back(x[f]);
        const double off = percentile(v, 0.5);
        ll[h] = 0;
        for (double x : v) ll[h] -= std::min((x - off) * (x - off) / 18.0, 4.5);
      }
      for (int a = 0; a < 3; ++a) {
        wins[a][f] += (ll[0] > ll[1 + 2 * a]) + (ll[0] > ll[2 + 2 * a]);
        losses[a][f] += (ll[0] < ll[1 + 2 * a]) + (ll[0] < ll[2 + 2 * a]);
      }
    }
  }
  for (int d = 0; d < 4; ++d)
    std::printf(
        "norm map %.1f m: residual at the surveyed position + %.0f m, offset removed: |B| "
        "median %.2f p90 %.2f uT, B_z median %.2f p90 %.2f uT (%zu steps)\n",
        cell, kDisplacements[d], percentile(resid[d][0], 0.5), percentile(resid[d][0], 0.9),
        percentile(resid[d][1], 0.5), percentile(resid[d][1], 0.9), resid[d][0].size());
  for (int a = 0; a < 3; ++a)
    std::printf(
        "norm map %.1f m: the surveyed track against it rotated by +-%.0f deg, better / worse: "
        "|B| %d / %d, B_z %d / %d of %d comparisons (the rest tied)\n",
        cell, kAngles[1 + 2 * a], wins[a][0], losses[a][0], wins[a][1], losses[a][1], 2 * compared);
}

}  // namespace pdr_localization
