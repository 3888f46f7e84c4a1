// Decode throughput: the goals are >= 5 M evdev events/s and >= 1 M HID reports/s on one core,
// negligible against a tablet's 200-250 Hz report rate. Run: build/bench/bench_input
#include <benchmark/benchmark.h>
#include <linux/input-event-codes.h>

#include <cmath>
#include <sstream>

#include "input/evdev_pen_decoder.hpp"
#include "input/evemu_reader.hpp"
#include "input/hid_pen_decoder.hpp"
#include "tests/input/pen_descriptor.hpp"

namespace {

using namespace hexpen::input;

EvdevDevice intuos_like() {
  EvdevDevice d;
  d.abs[ABS_X] = {0, 44704, 4, 0, 200};
  d.abs[ABS_Y] = {0, 27940, 4, 0, 200};
  d.abs[ABS_PRESSURE] = {0, 8191, 0, 0, 0};
  d.abs[ABS_TILT_X] = {-64, 63, 0, 0, 57};
  d.abs[ABS_TILT_Y] = {-64, 63, 0, 0, 57};
  d.keys = {BTN_TOOL_PEN, BTN_TOUCH, BTN_STYLUS};
  return d;
}

// A circle drawn with pressure: 6 events per frame, as a 200 Hz Intuos sends them.
std::vector<EvdevEvent> pen_stream(int frames) {
  std::vector<EvdevEvent> ev;
  ev.push_back({0, EV_KEY, BTN_TOOL_PEN, 1});
  for (int f = 0; f < frames; ++f) {
    std::int64_t t = f * 5000;
    ev.push_back({t, EV_ABS, ABS_X, int(22000 + 8000 * std::cos(f * 0.01))});
    ev.push_back({t, EV_ABS, ABS_Y, int(14000 + 8000 * std::sin(f * 0.01))});
    ev.push_back({t, EV_ABS, ABS_PRESSURE, 4000 + f % 1000});
    ev.push_back({t, EV_ABS, ABS_TILT_X, f % 60});
    ev.push_back({t, EV_KEY, BTN_TOUCH, 1});
    ev.push_back({t, EV_SYN, SYN_REPORT, 0});
  }
  return ev;
}

void BM_EvdevDecode(benchmark::State& state) {
  auto device = intuos_like();
  auto events = pen_stream(10000);
  for (auto _ : state) {
    EvdevPenDecoder decoder(device);
    double sum = 0;
    for (const auto& e : events)
      if (auto s = decoder.feed(e)) sum += s->pressure;
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * events.size());
  state.counters["events/s"] =
      benchmark::Counter(double(events.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_EvdevDecode);

// The latency one frame adds: the time to decode the 6 events of a 200 Hz frame into a sample
// (the Time column is per frame; the report interval is 5 ms).
void BM_EvdevFrameLatency(benchmark::State& state) {
  auto device = intuos_like();
  auto events = pen_stream(2);
  EvdevPenDecoder decoder(device);
  decoder.feed(events[0]);
  int f = 0;
  for (auto _ : state) {
    std::optional<PenSample> s;
    for (std::size_t i = 1; i < events.size() && i <= 6; ++i) {
      EvdevEvent e = events[i];
      e.value += f & 1;  // a changing frame
      s = decoder.feed(e);
    }
    ++f;
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_EvdevFrameLatency);

void BM_EvemuParse(benchmark::State& state) {
  std::ostringstream text;
  text << "N: bench pen\nI: 0003 056a 0315 0110\n";
  for (const auto& e : pen_stream(5000))
    text << "E: " << e.time_us / 1000000 << "." << std::string(6 - std::to_string(e.time_us % 1000000).size(), '0')
         << e.time_us % 1000000 << " " << std::hex << e.type << " " << e.code << std::dec << " "
         << e.value << "\n";
  const std::string data = text.str();
  std::size_t events = 0;
  for (auto _ : state) {
    std::istringstream in(data);
    events = read_evemu(in, "bench").events.size();
  }
  state.counters["events/s"] =
      benchmark::Counter(double(events), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_EvemuParse);

void BM_HidPenDecode(benchmark::State& state) {
  HidPenDecoder decoder(parse_hid_descriptor(hexpen::test::pen_descriptor(), "bench"));
  std::vector<std::vector<std::uint8_t>> reports;
  for (int f = 0; f < 1000; ++f)
    reports.push_back(hexpen::test::pen_report(0x21, 5000 + f, 4000 - f, f * 4, f - 500, 500 - f));
  for (auto _ : state) {
    double sum = 0;
    for (const auto& r : reports)
      if (auto s = decoder.decode(r, 0)) sum += s->x_mm;
    benchmark::DoNotOptimize(sum);
  }
  state.counters["reports/s"] =
      benchmark::Counter(double(reports.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_HidPenDecode);

}  // namespace
