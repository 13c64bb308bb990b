// libFuzzer harness for the pdr parser: arbitrary bytes (split), then a valid frame appended must
// still be decoded exactly (the parser always resynchronises).
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "pdr_driver/pdr_parser.h"
#include "pdr_driver/pdr_protocol_encode.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  pdr_driver::PdrParser p;
  std::vector<pdr_driver::Message> out;
  const size_t split = size ? data[0] % size : 0;
  p.feed(data, split, out);
  p.feed(data + split, size - split, out);
  if (p.counters().bytes != size) std::abort();
  // After at most 260 bytes of padding (longer than any frame) a valid frame must come through.
  std::vector<uint8_t> pad(260, 0x00);
  out.clear();
  p.feed(pad.data(), pad.size(), out);
  pdr_raw_sample_t s{};
  s.flags = PDR_FLAG_GYRO;
  s.accel_fs_g = 16;
  s.gyro_fs_dps = 2000;
  s.accel[0] = 1234;
  uint8_t buf[PDR_MAX_FRAME_SIZE];
  const size_t n = pdr_encode_raw_sample(buf, sizeof buf, 7, 99, &s);
  out.clear();
  p.feed(buf, n, out);
  bool found = false;
  for (const auto& m : out)
    if (const auto* x = std::get_if<pdr_driver::ImuSample>(&m))
      found = found || (x->sequence == 7 && x->accel.x() > 0);
  if (!found) std::abort();
  return 0;
}
