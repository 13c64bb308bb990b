// Minimal reader of Xsens MT Manager text exports for the tests (the production importer lives in
// pdr_driver): first line "Acquisition frequency: N Hz", a tab-separated header naming
// PacketCounter, Acc_X.., Gyr_X.., optionally Mag_X..; samples are timed by PacketCounter / N
// (missing packets leave gaps). Throws std::runtime_error naming the file and line on bad input.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace pdr_fusion {
namespace test {

struct XsensRecording {
  double rate_hz = 0.0;
  struct Row {
    long counter = 0;
    double t = 0.0;
    Eigen::Vector3d acc, gyr, mag;
  };
  std::vector<Row> rows;
  bool has_mag = false;
};

XsensRecording readXsensText(const std::string& path);

// Tiny reader of flat JSON objects: the value of `key` as a number, or as a list of numbers
// (nested lists are flattened in order). Throws std::runtime_error naming file and key.
double jsonNumber(const std::string& text, const std::string& key, const std::string& file);
std::vector<double> jsonNumberList(const std::string& text, const std::string& key,
                                   const std::string& file);
// Number of inner [a, b] pairs of a list of pairs.
std::size_t jsonPairCount(const std::string& text, const std::string& key, const std::string& file);
std::string readFile(const std::string& path);

}  // namespace test
}  // namespace pdr_fusion
