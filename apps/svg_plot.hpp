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
  bool markers = true;     // a dot at each point (off for time curves of hundreds of rows)
};

void write_svg_plot(const std::string& path, const std::string& title, const std::string& xlabel,
                    const std::string& ylabel, const std::vector<Series>& series);

}  // namespace rime::app

namespace rime::app {

// A particle "cloud chart" like the paper's fig. 3: one dot per particle, x/y in metres,
// colour per particle (CSS colour strings), drawn to scale.
void write_svg_particles(const std::string& path, const std::string& title, const std::vector<double>& x,
                         const std::vector<double>& y, const std::vector<std::string>& colour, double dot_radius);

}  // namespace rime::app
