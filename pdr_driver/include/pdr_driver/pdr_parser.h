// Parser of the project's own `pdr` frames (PROTOCOL.md): sync A5 5A, length, type, 16-bit
// sequence counter, 32-bit microsecond device timestamp, payload, CRC-16/CCITT-FALSE.
#pragma once

#include <vector>

#include "pdr_driver/sequence_tracker.h"
#include "pdr_driver/stream_parser.h"

namespace pdr_driver {

class PdrParser : public StreamParser {
 public:
  PdrParser();
  void feed(const uint8_t* data, std::size_t size, std::vector<Message>& out) override;
  void reset() override;
  std::size_t pendingBytes() const override { return buf_.size(); }
  // Times the device timestamp went backwards by more than half its range (module restart).
  uint64_t clockResets() const { return clock_resets_; }
  uint64_t malformedFrames() const { return malformed_; }

 private:
  void skipByte(std::size_t& pos);
  double deviceTime(uint32_t timestamp_us);
  void handle(const uint8_t* frame, std::vector<Message>& out);

  std::vector<uint8_t> buf_;
  bool skipping_ = false;
  SequenceTracker sequence_{16};
  bool clock_started_ = false;
  uint32_t last_timestamp_ = 0;
  uint64_t unwrapped_us_ = 0;
  uint64_t clock_resets_ = 0;
  uint64_t malformed_ = 0;
};

}  // namespace pdr_driver
