// SPDX-License-Identifier: MIT
// The data rows of a data/ CSV: comment lines start with '#', the first other line is the header.
#pragma once
#include <istream>
#include <sstream>
#include <string>
#include <vector>

inline std::vector<std::vector<std::string>> csv_rows(std::istream& in) {
  std::vector<std::vector<std::string>> out;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) { header = false; continue; }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    out.push_back(cells);
  }
  return out;
}
