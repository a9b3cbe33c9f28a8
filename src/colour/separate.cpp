// Colour separation under the multiply model (ours; docs/colour.md). Inks on paper filter
// light: a pixel covered by fractions c_k of pens with linear colours p_k reflects
// prod_k (1 - c_k (1 - p_k)) per linear sRGB channel (Demichel's independence assumption:
// layers drawn independently overlap at random). For each colour we minimise
// |Lab(model(c)) - Lab(photo)|^2 / 2 + w sum c_k + (w / 10) |c|^2 / 2 over c in [0, 1]^K by
// projected Levenberg-Marquardt. The linear ink term prefers the least ink, so a grey goes to
// black when a black pen exists (full black generation: three pens of ~c each give way to one
// of c); the small quadratic term keeps the solution unique where inks trade evenly. Colours
// are solved on a grid over the sRGB cube, each node warm-started from its neighbour, so
// coverages vary smoothly with colour and neighbouring stipples do not flicker between pens.
// Pixels interpolate tetrahedrally, as colour management does, so a grey stays on the grey
// axis (trilinear interpolation would mix in the neighbouring tints' other pens).
#include <algorithm>
#include <array>
#include <cmath>

#include "scribble/colour.hpp"
#include "scribble/error.hpp"

namespace scribble {

void SeparationOptions::validate() const {
  if (!(ink_weight >= 0.0 && ink_weight <= 1e4)) {
    throw OptionError("ink_weight", "must be 0..10000");
  }
  if (grid < 3 || grid > 65) throw OptionError("grid", "must be 3..65 levels");
}

namespace {

using Vec = std::vector<double>;
constexpr double kQuadraticShare = 0.1;

struct Problem {
  std::vector<std::array<double, 3>> absorb;  // 1 - p_k per linear channel
  double weight = 1.0;
  Lab target;

  Lab lab(const Vec& c) const {
    std::array<double, 3> r = {1.0, 1.0, 1.0};
    for (std::size_t k = 0; k < c.size(); ++k)
      for (int ch = 0; ch < 3; ++ch) r[ch] *= 1.0 - c[k] * absorb[k][ch];
    return lab_from_linear(r);
  }
  double quadratic() const { return weight * kQuadraticShare; }
  // The Lab error.
  Vec residual(const Vec& c) const {
    const Lab l = lab(c);
    return {l.l - target.l, l.a - target.a, l.b - target.b};
  }
  double cost(const Vec& c) const {
    const Vec r = residual(c);
    double s = 0.5 * (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    for (double v : c) s += weight * v + 0.5 * quadratic() * v * v;
    return s;
  }
};

// Solves the n x n system a x = b in place (Gaussian elimination, partial pivoting); false when
// singular.
bool solve_small(std::vector<double>& a, Vec& b, std::size_t n) {
  for (std::size_t col = 0; col < n; ++col) {
    std::size_t pivot = col;
    for (std::size_t r = col + 1; r < n; ++r)
      if (std::abs(a[r * n + col]) > std::abs(a[pivot * n + col])) pivot = r;
    if (!(std::abs(a[pivot * n + col]) > 1e-300)) return false;
    for (std::size_t k = 0; k < n; ++k) std::swap(a[col * n + k], a[pivot * n + k]);
    std::swap(b[col], b[pivot]);
    for (std::size_t r = col + 1; r < n; ++r) {
      const double f = a[r * n + col] / a[col * n + col];
      for (std::size_t k = col; k < n; ++k) a[r * n + k] -= f * a[col * n + k];
      b[r] -= f * b[col];
    }
  }
  for (std::size_t i = n; i-- > 0;) {
    for (std::size_t k = i + 1; k < n; ++k) b[i] -= a[i * n + k] * b[k];
    b[i] /= a[i * n + i];
  }
  return true;
}

constexpr int kMaxSteps = 60;
constexpr double kStep = 1e-6;  // forward-difference step of the Jacobian

// Projected Levenberg-Marquardt from `c`; returns the final cost, `c` the solution.
double minimise(const Problem& p, Vec& c) {
  const std::size_t k = c.size();
  double f = p.cost(c);
  double mu = 1e-3;
  for (int step = 0; step < kMaxSteps && mu < 1e10; ++step) {
    const Vec r = p.residual(c);
    std::vector<Vec> jac(k);  // columns
    for (std::size_t j = 0; j < k; ++j) {
      Vec cj = c;
      const double h = c[j] + kStep <= 1.0 ? kStep : -kStep;
      cj[j] += h;
      const Vec rj = p.residual(cj);
      jac[j].resize(r.size());
      for (std::size_t i = 0; i < r.size(); ++i) jac[j][i] = (rj[i] - r[i]) / h;
    }
    Vec g(k, 0.0);
    for (std::size_t j = 0; j < k; ++j) {
      g[j] = p.weight + p.quadratic() * c[j];
      for (std::size_t i = 0; i < r.size(); ++i) g[j] += jac[j][i] * r[i];
    }
    // Variables held at a bound by their gradient stay there this step.
    std::vector<std::size_t> free;
    for (std::size_t j = 0; j < k; ++j) {
      const bool held = (c[j] <= 0.0 && g[j] > 0.0) || (c[j] >= 1.0 && g[j] < 0.0);
      if (!held) free.push_back(j);
    }
    if (free.empty()) break;
    const std::size_t n = free.size();
    std::vector<double> a(n * n, 0.0);
    Vec b(n);
    for (std::size_t u = 0; u < n; ++u) {
      for (std::size_t v = 0; v < n; ++v) {
        double s = 0.0;
        for (std::size_t i = 0; i < r.size(); ++i) s += jac[free[u]][i] * jac[free[v]][i];
        a[u * n + v] = s;
      }
      a[u * n + u] += p.quadratic();
      a[u * n + u] *= 1.0 + mu;
      a[u * n + u] += 1e-12;
      b[u] = -g[free[u]];
    }
    if (!solve_small(a, b, n)) {
      mu *= 10.0;
      continue;
    }
    Vec next = c;
    for (std::size_t u = 0; u < n; ++u) next[free[u]] = std::clamp(c[free[u]] + b[u], 0.0, 1.0);
    const double f_next = p.cost(next);
    if (f_next < f) {
      const bool done = f - f_next < 1e-10 * (1.0 + f);
      c = std::move(next);
      f = f_next;
      mu = std::max(mu / 3.0, 1e-9);
      if (done) break;
    } else {
      mu *= 4.0;
    }
  }
  return f;
}

// Coverages of every grid node, node (i, j, l) at R = i / (n - 1), G = j, B = l, stored
// ((i * n + j) * n + l) * K + k.
std::vector<double> solve_grid(const std::vector<Pen>& pens, const SeparationOptions& o) {
  Problem p;
  p.weight = o.ink_weight;
  for (const Pen& pen : pens) p.absorb.push_back(absorption(pen.colour));
  const std::size_t k = pens.size();
  const int n = o.grid;
  std::vector<double> out(static_cast<std::size_t>(n) * n * n * k, 0.0);
  auto node = [&](int i, int j, int l) {
    return ((static_cast<std::size_t>(i) * n + j) * n + l) * k;
  };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int l = 0; l < n; ++l) {
        const double s = 1.0 / (n - 1);
        p.target =
            lab_from_linear({srgb_to_linear(i * s), srgb_to_linear(j * s), srgb_to_linear(l * s)});
        // Warm start from the neighbour solved before (along B, else G, else R), and a cold
        // start in the middle; the lower cost wins, the neighbour on a tie.
        const std::size_t from = l > 0   ? node(i, j, l - 1)
                                 : j > 0 ? node(i, j - 1, 0)
                                 : i > 0 ? node(i - 1, 0, 0)
                                         : node(0, 0, 0);
        Vec warm(out.begin() + static_cast<std::ptrdiff_t>(from),
                 out.begin() + static_cast<std::ptrdiff_t>(from + k));
        Vec cold(k, 0.5);
        const double f_warm = minimise(p, warm);
        const double f_cold = minimise(p, cold);
        const Vec& best = f_cold < f_warm - 1e-9 ? cold : warm;
        std::copy(best.begin(), best.end(),
                  out.begin() + static_cast<std::ptrdiff_t>(node(i, j, l)));
      }
    }
  }
  return out;
}

}  // namespace

Separation separate(const Image& image, const std::vector<Pen>& pens,
                    const SeparationOptions& options) {
  options.validate();
  if (pens.empty() || pens.size() > static_cast<std::size_t>(kMaxPens)) {
    throw OptionError("pens", "must be 1.." + std::to_string(kMaxPens) + " pens");
  }
  const std::vector<double> grid = solve_grid(pens, options);
  const std::size_t k = pens.size();
  const int n = options.grid;
  const std::size_t pixels = image.grey.size();
  std::vector<std::vector<double>> maps(k, std::vector<double>(pixels));
  for (std::size_t px = 0; px < pixels; ++px) {
    const Rgb c = pixel_colour(image, px);
    int i0[3];
    double t[3];
    const double v[3] = {c.r, c.g, c.b};
    for (int ch = 0; ch < 3; ++ch) {
      const double x = std::clamp(v[ch], 0.0, 1.0) * (n - 1);
      i0[ch] = std::min(static_cast<int>(x), n - 2);
      t[ch] = x - i0[ch];
    }
    int axis[3] = {0, 1, 2};
    std::sort(axis, axis + 3, [&](int a, int b) { return t[a] > t[b] || (t[a] == t[b] && a < b); });
    int at[3] = {i0[0], i0[1], i0[2]};
    const double w[4] = {1.0 - t[axis[0]], t[axis[0]] - t[axis[1]], t[axis[1]] - t[axis[2]],
                         t[axis[2]]};
    std::vector<double> sum(k, 0.0);
    for (int vertex = 0; vertex < 4; ++vertex) {
      if (vertex > 0) ++at[axis[vertex - 1]];
      const std::size_t node = ((static_cast<std::size_t>(at[0]) * n + at[1]) * n + at[2]) * k;
      for (std::size_t pen = 0; pen < k; ++pen) sum[pen] += w[vertex] * grid[node + pen];
    }
    for (std::size_t pen = 0; pen < k; ++pen) maps[pen][px] = std::clamp(sum[pen], 0.0, 1.0);
  }
  Separation s;
  for (auto& m : maps) s.coverage.emplace_back(image.width, image.height, std::move(m));
  return s;
}

}  // namespace scribble
