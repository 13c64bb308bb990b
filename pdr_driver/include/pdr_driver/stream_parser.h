// Interface of the byte-stream protocol parsers: pure state machines, no I/O, no logging.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pdr_driver/messages.h"

namespace pdr_driver {

class StreamParser {
 public:
  virtual ~StreamParser() = default;
  // Consumes `size` bytes (any split: frames may span calls) and appends decoded messages to out.
  virtual void feed(const uint8_t* data, std::size_t size, std::vector<Message>& out) = 0;
  // Forgets any partial frame (after a reconnect); counters are kept.
  virtual void reset() = 0;
  // Bytes held as the start of a frame (or line) not complete yet: at the end of a byte log, a
  // frame the log cut short.
  virtual std::size_t pendingBytes() const = 0;
  const ParserCounters& counters() const { return counters_; }

 protected:
  ParserCounters counters_;
};

}  // namespace pdr_driver
