// Synthetic test charts for measuring the tone law (algorithms.md section 5): a linear ramp
// and a 4 x 4 chart of flat patches on white, both with exactly known darkness.
#include "scribble/chart.hpp"

#include <algorithm>
#include <string>

#include "scribble/error.hpp"
#include "scribble/evaluate.hpp"

namespace scribble {

namespace {

constexpr int kPatchGrid = 4;
constexpr int kMaxSide = 32768;

void check_size(int width, int height) {
  if (width < 1 || width > kMaxSide) {
    throw OptionError("width", "must be in 1.." + std::to_string(kMaxSide));
  }
  if (height < 1 || height > kMaxSide) {
    throw OptionError("height", "must be in 1.." + std::to_string(kMaxSide));
  }
  if (static_cast<std::size_t>(width) * static_cast<std::size_t>(height) > kDefaultMaxPixels) {
    throw OptionError("width", "chart of " + std::to_string(width) + "x" + std::to_string(height) +
                                   " is larger than " + std::to_string(kDefaultMaxPixels) +
                                   " pixels");
  }
}

// Starts and ends of `count` equal cells along a side of `size` pixels with margin and gaps
// `m`, the leftover pixels split between the two outer margins.
void lay_out(int size, int m, std::vector<int>& starts, int& cell) {
  cell = (size - (kPatchGrid + 1) * m) / kPatchGrid;
  if (cell < 1) throw Error("chart", "too small for 4 x 4 patches");
  const int offset = m + (size - (kPatchGrid + 1) * m - kPatchGrid * cell) / 2;
  starts.clear();
  for (int i = 0; i < kPatchGrid; ++i) starts.push_back(offset + i * (cell + m));
}

}  // namespace

ChartKind parse_chart_kind(std::string_view name) {
  if (name == "ramp") return ChartKind::kRamp;
  if (name == "patches") return ChartKind::kPatches;
  throw OptionError("kind", "unknown chart '" + std::string(name) + "' (ramp, patches)");
}

std::string_view chart_kind_name(ChartKind kind) {
  return kind == ChartKind::kRamp ? "ramp" : "patches";
}

std::vector<ChartPatch> chart_patches(int width, int height) {
  check_size(width, height);
  const int m = std::max(1, std::min(width, height) / 24);
  std::vector<int> xs, ys;
  int cw = 0, ch = 0;
  lay_out(width, m, xs, cw);
  lay_out(height, m, ys, ch);
  std::vector<ChartPatch> patches;
  for (int j = 0; j < kPatchGrid; ++j) {
    for (int i = 0; i < kPatchGrid; ++i) {
      const int k = j * kPatchGrid + i;
      patches.push_back({xs[i], ys[j], xs[i] + cw, ys[j] + ch, 0.05 + 0.06 * k});
    }
  }
  return patches;
}

std::vector<PatchTone> measure_patches(const Coverage& coverage,
                                       const std::vector<ChartPatch>& patches, int inset) {
  std::vector<PatchTone> out;
  for (const ChartPatch& p : patches) {
    PatchTone t;
    t.target = p.darkness;
    const int x0 = std::max(0, p.x0 + inset), x1 = std::min(coverage.width, p.x1 - inset);
    const int y0 = std::max(0, p.y0 + inset), y1 = std::min(coverage.height, p.y1 - inset);
    double sum = 0.0;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x)
        sum += coverage.ink[static_cast<std::size_t>(y) * coverage.width + x];
    }
    if (x1 > x0 && y1 > y0) {
      t.pixels = static_cast<std::size_t>(x1 - x0) * static_cast<std::size_t>(y1 - y0);
      t.rendered = sum / static_cast<double>(t.pixels);
    }
    out.push_back(t);
  }
  return out;
}

Image make_chart(ChartKind kind, int width, int height) {
  check_size(width, height);
  Image image;
  image.width = width;
  image.height = height;
  image.grey.assign(static_cast<std::size_t>(width) * height, 1.0f);
  if (kind == ChartKind::kRamp) {
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        image.grey[static_cast<std::size_t>(y) * width + x] =
            static_cast<float>(1.0 - (x + 0.5) / width);
      }
    }
    return image;
  }
  for (const ChartPatch& p : chart_patches(width, height)) {
    for (int y = p.y0; y < p.y1; ++y) {
      for (int x = p.x0; x < p.x1; ++x) {
        image.grey[static_cast<std::size_t>(y) * width + x] = static_cast<float>(1.0 - p.darkness);
      }
    }
  }
  return image;
}

}  // namespace scribble
