// Separable Gaussian blur for tone evaluation (algorithms.md section 5). Two 1-D passes, each
// written as "for every tap, add a shifted row" so the inner loop is contiguous and
// vectorises. Borders are renormalised (normalised convolution, Knutsson & Westin 1993):
// dividing by the blurred indicator of the image keeps flat regions flat at the edges, and
// since the indicator is separable each pass divides by its own 1-D weight sum.
#include "evaluate/blur.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "scribble/evaluate.hpp"

namespace scribble::detail {

std::vector<double> gaussian_kernel(double sigma, int max_radius) {
  if (!(sigma > 0.0)) return {1.0};
  const double r_wanted = std::ceil(3.5 * sigma);
  const int r =
      static_cast<int>(std::clamp(r_wanted, 1.0, static_cast<double>(std::max(1, max_radius))));
  std::vector<double> w(static_cast<std::size_t>(2 * r + 1));
  double sum = 0.0;
  for (int k = -r; k <= r; ++k) {
    const double v = std::exp(-0.5 * (k / sigma) * (k / sigma));
    w[static_cast<std::size_t>(k + r)] = v;
    sum += v;
  }
  for (double& v : w) v /= sum;
  return w;
}

namespace {

// Weight of the kernel that lands inside [0, n) when centred at each position.
std::vector<double> inside_weights(const std::vector<double>& w, int n) {
  const int r = static_cast<int>(w.size() / 2);
  std::vector<double> norm(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i) {
    const int k0 = std::max(-r, -i);
    const int k1 = std::min(r, n - 1 - i);
    double s = 0.0;
    for (int k = k0; k <= k1; ++k) s += w[static_cast<std::size_t>(k + r)];
    norm[static_cast<std::size_t>(i)] = 1.0 / s;
  }
  return norm;
}

}  // namespace

std::vector<double> gaussian_blur(const std::vector<double>& image, int width, int height,
                                  double sigma) {
  if (!(sigma > 0.0) || width <= 0 || height <= 0) return image;
  const std::vector<double> w = gaussian_kernel(sigma, std::max(width, height));
  const int r = static_cast<int>(w.size() / 2);
  const std::size_t W = static_cast<std::size_t>(width);

  // Horizontal pass, through a zero-padded copy of each row.
  std::vector<double> tmp(image.size(), 0.0);
  {
    const std::vector<double> norm = inside_weights(w, width);
    std::vector<double> padded(W + 2 * static_cast<std::size_t>(r), 0.0);
    for (int y = 0; y < height; ++y) {
      const double* src = &image[static_cast<std::size_t>(y) * W];
      std::copy(src, src + W, padded.begin() + r);
      double* dst = &tmp[static_cast<std::size_t>(y) * W];
      for (std::size_t k = 0; k < w.size(); ++k) {
        const double wk = w[k];
        const double* p = padded.data() + k;
        for (std::size_t x = 0; x < W; ++x) dst[x] += wk * p[x];
      }
      for (std::size_t x = 0; x < W; ++x) dst[x] *= norm[x];
    }
  }
  // Vertical pass: each output row is a weighted sum of whole input rows.
  std::vector<double> out(image.size(), 0.0);
  const std::vector<double> norm = inside_weights(w, height);
  for (int y = 0; y < height; ++y) {
    double* dst = &out[static_cast<std::size_t>(y) * W];
    const int k0 = std::max(-r, -y);
    const int k1 = std::min(r, height - 1 - y);
    for (int k = k0; k <= k1; ++k) {
      const double wk = w[static_cast<std::size_t>(k + r)];
      const double* src = &tmp[static_cast<std::size_t>(y + k) * W];
      for (std::size_t x = 0; x < W; ++x) dst[x] += wk * src[x];
    }
    const double ny = norm[static_cast<std::size_t>(y)];
    for (std::size_t x = 0; x < W; ++x) dst[x] *= ny;
  }
  return out;
}

}  // namespace scribble::detail

namespace scribble {

std::vector<double> gaussian_blur(const std::vector<double>& image, int width, int height,
                                  double sigma) {
  return detail::gaussian_blur(image, width, height, sigma);
}

}  // namespace scribble
