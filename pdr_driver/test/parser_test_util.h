// Helpers shared by the parser tests.
#pragma once

#include <cstdint>
#include <variant>
#include <vector>

#include "pdr_driver/stream_parser.h"

namespace pdr_driver {
namespace test {

inline std::vector<Message> feedAll(StreamParser& p, const std::vector<uint8_t>& bytes) {
  std::vector<Message> out;
  p.feed(bytes.data(), bytes.size(), out);
  return out;
}

inline std::vector<Message> feedSplit(StreamParser& p, const std::vector<uint8_t>& bytes,
                                      std::size_t split) {
  std::vector<Message> out;
  p.feed(bytes.data(), split, out);
  p.feed(bytes.data() + split, bytes.size() - split, out);
  return out;
}

inline std::vector<Message> feedBytewise(StreamParser& p, const std::vector<uint8_t>& bytes) {
  std::vector<Message> out;
  for (uint8_t b : bytes) p.feed(&b, 1, out);
  return out;
}

template <typename T>
std::vector<T> only(const std::vector<Message>& msgs) {
  std::vector<T> r;
  for (const auto& m : msgs)
    if (const T* v = std::get_if<T>(&m)) r.push_back(*v);
  return r;
}

inline void append(std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  a.insert(a.end(), b.begin(), b.end());
}

}  // namespace test
}  // namespace pdr_driver
