// Command-line helpers shared by the benchmarks.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace scribble::bench {

// "0.1,1,10" -> {0.1, 1, 10} (std::stod: throws on a malformed number).
inline std::vector<double> parse_list(const std::string& s) {
  std::vector<double> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(std::stod(item));
  return out;
}

}  // namespace scribble::bench
