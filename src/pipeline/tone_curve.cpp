#include "pipeline/tone_curve.hpp"

#include <algorithm>
#include <utility>

namespace scribble::detail {

Lut identity_lut() {
  Lut g(kLutSize);
  for (int i = 0; i < kLutSize; ++i) g[i] = i / double(kLutSize - 1);
  return g;
}

double lookup(const Lut& g, double d) {
  const double x = std::max(d, 0.0) * (kLutSize - 1);
  const int i = std::min(static_cast<int>(x), kLutSize - 2);
  return g[i] + (x - i) * (g[i + 1] - g[i]);
}

DensityMap corrected(const DensityMap& dark, const Lut& g) {
  const double top = std::max(1.0, g.back());
  std::vector<double> v(dark.values().size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = lookup(g, dark.values()[i]) / top;
  return DensityMap(dark.width(), dark.height(), std::move(v));
}

// Not a running maximum: that would let one small bin -- a few bright pixels amid dark ones,
// bridged by lines, which the local correction is for -- raise the whole light end of the
// curve, and its inversion would then starve every light tone of stipples (A3 voronoi with a
// 0.5 mm pen: the light half of camera got 1-4 % of its darkness after two passes).
std::vector<double> monotone_fit(const std::vector<ToneBin>& bins) {
  struct Block {
    double sum = 0.0, weight = 0.0;
    int size = 0;
    double mean() const { return sum / weight; }
  };
  std::vector<Block> blocks;
  for (const ToneBin& b : bins) {
    const double w = static_cast<double>(b.count);
    blocks.push_back({b.rendered_mean * w, w, 1});
    while (blocks.size() > 1 && blocks[blocks.size() - 2].mean() >= blocks.back().mean()) {
      const Block last = blocks.back();
      blocks.pop_back();
      blocks.back().sum += last.sum;
      blocks.back().weight += last.weight;
      blocks.back().size += last.size;
    }
  }
  std::vector<double> fit;
  for (const Block& b : blocks) fit.insert(fit.end(), static_cast<std::size_t>(b.size), b.mean());
  return fit;
}

Lut update_lut(const Lut& g, const std::vector<ToneBin>& curve) {
  std::vector<ToneBin> bins;
  for (const ToneBin& b : curve) {
    if (b.count >= 16) bins.push_back(b);
  }
  const std::vector<double> fit = monotone_fit(bins);
  std::vector<std::pair<double, double>> r{{0.0, 0.0}};  // (target, rendered), increasing
  for (std::size_t k = 0; k < bins.size(); ++k) {
    r.emplace_back(bins[k].target_mean, std::max(fit[k], r.back().second + 1e-6));
  }
  if (r.size() < 3) return g;
  Lut out(kLutSize);
  for (int i = 0; i < kLutSize; ++i) {
    const double d = i / double(kLutSize - 1);
    double t = r.back().first;
    for (std::size_t k = 1; k < r.size(); ++k) {
      if (d <= r[k].second) {
        const double f = (d - r[k - 1].second) / (r[k].second - r[k - 1].second);
        t = r[k - 1].first + f * (r[k].first - r[k - 1].first);
        break;
      }
    }
    if (d > r.back().second) {
      // Darker than anything rendered: extend the curve with its last slope (at least 1/4).
      const auto& [t1, r1] = r[r.size() - 2];
      const auto& [t2, r2] = r.back();
      const double slope = std::max(0.25, (r2 - r1) / std::max(1e-6, t2 - t1));
      t = t2 + (d - r2) / slope;
    }
    out[i] = std::clamp(lookup(g, t), 0.0, kLutMax);
  }
  for (int i = 1; i < kLutSize; ++i) out[i] = std::max(out[i], out[i - 1]);
  return out;
}

}  // namespace scribble::detail
