// Parser throughput per protocol and byte-to-sample latency through a real pseudo-terminal.
// Built when PDR_BUILD_BENCH is ON.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "pdr_driver/csv_stream_parser.h"
#include "pdr_driver/pdr_parser.h"
#include "pdr_driver/pdr_protocol_encode.h"
#include "pdr_driver/transport.h"
#include "pdr_driver/witmotion.h"

using namespace pdr_driver;

namespace {

ImuSample sampleAt(int i) {
  ImuSample s;
  s.accel = {0.1 * std::sin(i * 0.1), 0.2, 9.81};
  s.gyro = {0.01 * (i % 3), -0.2, 0.05};
  s.has_gyro = true;
  s.has_mag = true;
  s.mag = {20e-6, -3e-6, 40e-6};
  return s;
}

std::vector<uint8_t> witmotionStream(int n) {
  std::vector<uint8_t> b;
  WitmotionEncodeOptions o;
  o.angles = true;
  for (int i = 0; i < n; ++i) {
    const auto f = encodeWitmotionSample(sampleAt(i), WitmotionRanges{}, o);
    b.insert(b.end(), f.begin(), f.end());
  }
  return b;
}

std::vector<uint8_t> pdrStream(int n) {
  std::vector<uint8_t> b;
  for (int i = 0; i < n; ++i) {
    pdr_raw_sample_t s{};
    s.flags = PDR_FLAG_GYRO | PDR_FLAG_MAG;
    s.accel_fs_g = 16;
    s.gyro_fs_dps = 2000;
    s.mag_fs_ut = 4900;
    s.accel[0] = static_cast<int16_t>(i);
    s.accel[2] = 2048;
    uint8_t buf[PDR_MAX_FRAME_SIZE];
    const size_t k = pdr_encode_raw_sample(buf, sizeof buf, static_cast<uint16_t>(i),
                                           static_cast<uint32_t>(i) * 10000u, &s);
    b.insert(b.end(), buf, buf + k);
  }
  return b;
}

std::vector<uint8_t> csvStream(int n) {
  std::string s;
  char line[160];
  for (int i = 0; i < n; ++i) {
    std::snprintf(line, sizeof line, "%.3f,0.1234,-0.2345,9.8123,0.0123,-0.0234,0.0345\n",
                  i * 0.01);
    s += line;
  }
  return std::vector<uint8_t>(s.begin(), s.end());
}

template <typename P>
void run(benchmark::State& state, const std::vector<uint8_t>& bytes) {
  const std::size_t chunk = static_cast<std::size_t>(state.range(0));
  std::vector<Message> out;
  out.reserve(8192);
  std::size_t samples = 0;
  for (auto _ : state) {
    P p;
    for (std::size_t off = 0; off < bytes.size(); off += chunk) {
      out.clear();
      p.feed(bytes.data() + off, std::min(chunk, bytes.size() - off), out);
      samples += out.size();
    }
    benchmark::DoNotOptimize(samples);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes.size()));
}

void BM_Witmotion(benchmark::State& s) { run<WitmotionParser>(s, witmotionStream(20000)); }
void BM_Pdr(benchmark::State& s) { run<PdrParser>(s, pdrStream(20000)); }
void BM_Csv(benchmark::State& s) { run<CsvStreamParser>(s, csvStream(20000)); }
BENCHMARK(BM_Witmotion)->Arg(64)->Arg(4096);
BENCHMARK(BM_Pdr)->Arg(64)->Arg(4096);
BENCHMARK(BM_Csv)->Arg(64)->Arg(4096);

// One WitMotion period written into a pty master; time until the parser on the slave side
// (TtyTransport read + parse) emits the sample. Reports the median as the manual time.
void BM_PtyByteToSample(benchmark::State& state) {
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  grantpt(master);
  unlockpt(master);
  TtyTransport t(ptsname(master), 115200);
  std::string error;
  if (!t.open(error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  const auto frame = encodeWitmotionSample(sampleAt(1), WitmotionRanges{});
  WitmotionParser p;
  std::vector<Message> out;
  uint8_t buf[512];
  std::vector<double> lat;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    if (::write(master, frame.data(), frame.size()) != static_cast<ssize_t>(frame.size())) break;
    out.clear();
    while (out.empty()) {
      const long n = t.read(buf, sizeof buf, 1.0, error);
      if (n < 0) break;
      p.feed(buf, static_cast<std::size_t>(n), out);
    }
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.SetIterationTime(dt);
    lat.push_back(dt);
  }
  std::sort(lat.begin(), lat.end());
  if (!lat.empty()) state.counters["median_us"] = lat[lat.size() / 2] * 1e6;
  t.close();
  ::close(master);
}
BENCHMARK(BM_PtyByteToSample)->UseManualTime()->Iterations(2000);

}  // namespace

BENCHMARK_MAIN();
