// Standard normal draws by the ziggurat method (Marsaglia & Tsang 2000, 256 layers, with
// Doornik's 2005 use of independent bits for the layer and the abscissa): one 64-bit engine draw
// and no transcendental function for 99 % of the samples, about four times cheaper than
// std::normal_distribution's polar method, which dominated the particle filter's step cost.
// Exact in distribution (the rejection steps make it so, up to the 53-bit uniform).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <random>

namespace pdr_localization {

class NormalSampler {
 public:
  // The rectangle test inline (99 % of the draws); the wedges and the tail out of line, continuing
  // the same loop (the same engine draws and results as one loop).
  template <typename Engine>
  double operator()(Engine& rng) const {
    static_assert(Engine::max() - Engine::min() == 0xFFFFFFFFFFFFFFFFULL,
                  "NormalSampler needs a 64-bit engine");
    const std::uint64_t r = rng() - Engine::min();
    const int i = static_cast<int>(r & 0xFF);
    const double u = 2.0 * (static_cast<double>(r >> 11) * 0x1.0p-53) - 1.0;  // [-1, 1)
    if (std::fabs(u) < tables_.ratio[i]) return u * tables_.x[i];  // inside the layer's rectangle
    return outside(rng, i, u);
  }

 private:
  static constexpr int kLayers = 256;
  static constexpr double kR = 3.6541528853610088;   // start of the tail
  static constexpr double kArea = 0.00492867323399;  // area of each layer
  struct Tables {
    std::array<double, kLayers + 1> x{};
    std::array<double, kLayers> ratio{};
    Tables() {
      const double f = std::exp(-0.5 * kR * kR);
      x[0] = kArea / f;
      x[1] = kR;
      x[kLayers] = 0.0;
      for (int i = 2; i < kLayers; ++i) {
        x[i] = std::sqrt(-2.0 * std::log(kArea / x[i - 1] + std::exp(-0.5 * x[i - 1] * x[i - 1])));
      }
      for (int i = 0; i < kLayers; ++i) ratio[i] = x[i + 1] / x[i];
    }
  };
  Tables tables_;  // 4 KiB, built once per sampler
  // Draw (i, u) fell outside layer i's rectangle: the wedge or tail test, then further draws.
  template <typename Engine>
  [[gnu::noinline]] double outside(Engine& rng, int i, double u) const {
    const Tables& t = tables_;
    for (;;) {
      if (i == 0) return tail(rng, u < 0.0);
      const double x = u * t.x[i];
      const double f0 = std::exp(-0.5 * (t.x[i] * t.x[i] - x * x));
      const double f1 = std::exp(-0.5 * (t.x[i + 1] * t.x[i + 1] - x * x));
      if (f1 + uniform(rng) * (f0 - f1) < 1.0) return x;
      const std::uint64_t r = rng() - Engine::min();
      i = static_cast<int>(r & 0xFF);
      u = 2.0 * (static_cast<double>(r >> 11) * 0x1.0p-53) - 1.0;
      if (std::fabs(u) < t.ratio[i]) return u * t.x[i];
    }
  }
  template <typename Engine>
  static double uniform(Engine& rng) {  // (0, 1]
    return (static_cast<double>((rng() - Engine::min()) >> 11) + 1.0) * 0x1.0p-53;
  }
  template <typename Engine>
  static double tail(Engine& rng, bool negative) {
    double x, y;
    do {
      x = std::log(uniform(rng)) / kR;
      y = std::log(uniform(rng));
    } while (-2.0 * y < x * x);
    return negative ? x - kR : kR - x;
  }
};

}  // namespace pdr_localization
