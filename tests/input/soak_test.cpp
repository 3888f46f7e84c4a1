// Soak: every real capture of ../shared/data/tablet through the whole input pipeline (reader,
// decoder, stroke builder, pen source and stroke stream), round after round in one process; the
// heap in use must not grow from the first round to the last. Run under ASan/UBSan by
// `scripts/test --sanitize`; HEXPEN_SOAK_ROUNDS sets the rounds (default 3).
#include <gtest/gtest.h>
#include <malloc.h>

#include <cstdlib>
#include <filesystem>

#include "input/evdev_recording.hpp"
#include "input/replay_summary.hpp"
#include "input/stroke_stream.hpp"
#include "tests/shared_data.hpp"

#if defined(__SANITIZE_ADDRESS__)
// From ASan's runtime (GCC ships no header declaring it): the heap in use, without the
// quarantine of freed blocks that makes the process's RSS meaningless under ASan.
extern "C" std::size_t __sanitizer_get_current_allocated_bytes();
#endif

namespace hexpen::input {
namespace {

namespace fs = std::filesystem;

std::size_t heap_in_use() {
#if defined(__SANITIZE_ADDRESS__)
  return __sanitizer_get_current_allocated_bytes();
#else
  return mallinfo2().uordblks;
#endif
}

std::vector<std::string> captures(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const auto name = e.path().filename().string();
    if (!e.is_regular_file()) continue;
    if (name.ends_with(".hid") || name.find(".evemu") != std::string::npos || name.find("evtest") != std::string::npos)
      out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct RoundFigures {
  std::size_t files = 0, failed = 0, samples = 0, strokes = 0;
};

RoundFigures one_round(const std::vector<std::string>& files) {
  RoundFigures f;
  for (const auto& path : files) {
    ++f.files;
    try {
      const auto replay = replay_recording(path, RecordingFormat::Auto, true);
      for (std::size_t d = 0; d < replay.devices.size(); ++d) {
        auto source = open_recording_source(path, RecordingFormat::Auto, d, false);
        const auto end = read_strokes(*source, [&](Stroke&&) { ++f.strokes; });
        f.samples += end.samples;
      }
    } catch (const RecordingError&) {
      ++f.failed;  // an excerpt the readers refuse, with a message: fine, and counted
    }
  }
  return f;
}

TEST(Soak, EveryCaptureRoundAfterRoundWithoutHeapGrowth) {
  const auto dir = test::shared_data("tablet");
  HEXPEN_REQUIRE_SHARED(dir);
  const auto files = captures(dir);
  ASSERT_GT(files.size(), 30u);
  const int rounds = std::getenv("HEXPEN_SOAK_ROUNDS") ? std::max(2, std::atoi(std::getenv("HEXPEN_SOAK_ROUNDS"))) : 3;
  const auto first = one_round(files);
  const std::size_t after_first = heap_in_use();
  for (int r = 1; r < rounds; ++r) {
    const auto again = one_round(files);
    EXPECT_EQ(again.samples, first.samples);
    EXPECT_EQ(again.strokes, first.strokes);
  }
  const std::size_t after_last = heap_in_use();
  const long long growth = (long long)after_last - (long long)after_first;
  RecordProperty("files", int(first.files));
  RecordProperty("strokes_per_round", int(first.strokes));
  RecordProperty("heap_growth_bytes", int(growth));
  std::printf("soak: %zu captures (%zu refused), %zu samples and %zu strokes a round, %d rounds, heap %zu -> %zu bytes\n",
              first.files, first.failed, first.samples, first.strokes, rounds, after_first, after_last);
  EXPECT_LT(growth, 64 * 1024);
}

}  // namespace
}  // namespace hexpen::input
