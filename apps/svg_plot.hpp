// SPDX-License-Identifier: MIT
// A small SVG line plot: written directly, so plots need no plotting package at run time.
#pragma once
#include <string>
#include <vector>

namespace rime::app {

struct Series {
  std::string name;
  std::vector<double> x, y;
  bool reference = false;  // drawn dashed, without markers
};

void write_svg_plot(const std::string& path, const std::string& title, const std::string& xlabel,
                    const std::string& ylabel, const std::vector<Series>& series);

}  // namespace rime::app
