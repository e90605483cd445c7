// text_lines: the lines of a text file, for tests that compare written tables line by line.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace freeboard::testing {

inline std::vector<std::string> lines_of(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace freeboard::testing
