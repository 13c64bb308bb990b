// How fast the simulator makes data: the tests and the demo simulate minutes of walking.
#include <benchmark/benchmark.h>

#include "pdr_sim/scenario_yaml.h"
#include "pdr_sim/simulation.h"

namespace {

void BM_SimulateLoopOneMinute(benchmark::State& state) {
  pdr_sim::Scenario sc = pdr_sim::loadScenario("loop");
  sc.duration = 60.0;
  size_t samples = 0;
  for (auto _ : state) {
    const pdr_sim::SimulationResult r = pdr_sim::simulate(sc, 1);
    samples += r.samples.size();
    benchmark::DoNotOptimize(r.samples.back().accel);
  }
  state.counters["samples/s"] =
      benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulateLoopOneMinute)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
