// What tf2 reports in this process: a tf2_ros::Buffer warns through console_bridge (to stderr, not
// to rosout), e.g. "TF_REPEATED_DATA ignoring data with redundant timestamp" when a second
// transform arrives at a stamp it already holds (and drops it). While an instance lives, every
// console_bridge message is recorded, and still printed.
#pragma once

#include <console_bridge/console.h>

#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

namespace pdr_localization {
namespace testing {

class ConsoleBridgeRecorder : public console_bridge::OutputHandler {
 public:
  ConsoleBridgeRecorder() { console_bridge::useOutputHandler(this); }
  ~ConsoleBridgeRecorder() override { console_bridge::restorePreviousOutputHandler(); }
  ConsoleBridgeRecorder(const ConsoleBridgeRecorder&) = delete;
  ConsoleBridgeRecorder& operator=(const ConsoleBridgeRecorder&) = delete;

  void log(const std::string& text, console_bridge::LogLevel, const char* file, int line) override {
    std::fprintf(stderr, "console_bridge: %s (%s:%d)\n", text.c_str(), file, line);
    std::lock_guard<std::mutex> lock(mutex_);
    lines_.push_back(text);
  }

  // The messages recorded so far that contain `what`.
  std::vector<std::string> containing(const std::string& what) const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::string> out;
    for (const std::string& l : lines_) {
      if (l.find(what) != std::string::npos) out.push_back(l);
    }
    return out;
  }

 private:
  mutable std::mutex mutex_;  // the listener's thread logs
  std::vector<std::string> lines_;
};

}  // namespace testing
}  // namespace pdr_localization
