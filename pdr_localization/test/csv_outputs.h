// The CSV files the tools write (steps.csv, poses.csv, errors.csv, ...), read back by the tests
// that run them as processes.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace pdr_localization {
namespace testing {

// The file's lines, without their line ends.
inline std::vector<std::string> lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}

// The rows of a CSV with a header, as numbers (std::stod: "nan" is NaN).
inline std::vector<std::vector<double>> table(const std::string& path) {
  std::vector<std::vector<double>> rows;
  const auto l = lines(path);
  for (std::size_t k = 1; k < l.size(); ++k) {
    std::vector<double> v;
    std::istringstream in(l[k]);
    std::string f;
    while (std::getline(in, f, ',')) v.push_back(std::stod(f));
    rows.push_back(v);
  }
  return rows;
}

}  // namespace testing
}  // namespace pdr_localization
