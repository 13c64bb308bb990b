// libFuzzer harness for the csv stream parser, the port URL parser and the ~csv_columns parser
// (all take text).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "pdr_driver/csv_stream_parser.h"
#include "pdr_driver/csv_units.h"
#include "pdr_driver/transport.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  pdr_driver::CsvStreamParser p;
  std::vector<pdr_driver::Message> out;
  const size_t split = size ? data[0] % size : 0;
  p.feed(data, split, out);
  p.feed(data + split, size - split, out);
  for (const auto& m : out) {
    const auto* s = std::get_if<pdr_driver::ImuSample>(&m);
    if (s == nullptr || !s->accel.allFinite() || !s->gyro.allFinite() || !std::isfinite(s->t))
      std::abort();
  }
  // With a pressure column: every pressure published is a plausible barometer reading.
  pdr_driver::CsvLayout with_p;
  with_p.fields = {0, 1, 2, 3, 10};
  pdr_driver::CsvStreamParser pp(with_p);
  out.clear();
  pp.feed(data, size, out);
  for (const auto& m : out) {
    const auto* q = std::get_if<pdr_driver::PressureSample>(&m);
    if (q != nullptr && !(q->pressure >= pdr_driver::kMinPlausiblePressure &&
                          q->pressure <= pdr_driver::kMaxPlausiblePressure))
      std::abort();
  }
  pdr_driver::PortSpec spec;
  std::string error;
  const std::string url(reinterpret_cast<const char*>(data), size);
  if (!pdr_driver::parsePortUrl(url, spec, error) && error.empty()) std::abort();
  pdr_driver::CsvLayout layout;
  error.clear();
  if (!pdr_driver::parseCsvColumns(url, layout, error) && error.empty()) std::abort();
  return 0;
}
