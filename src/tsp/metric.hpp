// Distance functions the tour solver optimises: plain Euclidean (TSP Art) and the integer
// distances of TSPLIB95 (Reinelt 1991).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "scribble/geometry.hpp"
#include "scribble/tsp.hpp"

namespace scribble::detail {

enum class MetricKind { euclid, euc_2d, ceil_2d, att, geo, man_2d, max_2d };

MetricKind metric_kind(EdgeWeightType type);

class Metric {
 public:
  Metric(MetricKind kind, const std::vector<Point>& points);

  [[gnu::always_inline]] double operator()(int i, int j) const {
    const double dx = x_[i] - x_[j];
    const double dy = y_[i] - y_[j];
    switch (kind_) {
      case MetricKind::euclid:
        return std::sqrt(dx * dx + dy * dy);
      case MetricKind::euc_2d:
        return nint(std::sqrt(dx * dx + dy * dy));
      case MetricKind::ceil_2d:
        return std::ceil(std::sqrt(dx * dx + dy * dy));
      case MetricKind::att: {
        const double r = std::sqrt((dx * dx + dy * dy) / 10.0);
        const double t = std::floor(r + 0.5);
        return t < r ? t + 1.0 : t;
      }
      case MetricKind::man_2d:
        return std::floor(std::fabs(dx) + std::fabs(dy) + 0.5);
      case MetricKind::max_2d:
        return std::floor(std::fmax(std::fabs(dx), std::fabs(dy)) + 0.5);
      case MetricKind::geo:
        return geo(i, j);
    }
    return 0.0;
  }

  MetricKind kind() const { return kind_; }
  // Integer-valued distances: gains below 0.5 are ties.
  bool integral() const { return kind_ != MetricKind::euclid; }

 private:
  [[gnu::noinline]] double geo(int i, int j) const;
  // floor(v + 0.5) for v >= 0; the integer conversion is cheaper than floor without SSE4.1.
  static double nint(double v) {
    return v < 4e15 ? static_cast<double>(static_cast<std::int64_t>(v + 0.5)) : std::floor(v + 0.5);
  }

  MetricKind kind_;
  std::vector<double> x_, y_;  // coordinates; latitude/longitude in radians for GEO
};

// Length of the closed tour `order` under `d`.
double closed_length(const Metric& d, const std::vector<int>& order);

}  // namespace scribble::detail
