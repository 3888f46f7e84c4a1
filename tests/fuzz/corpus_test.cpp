// Every fuzz target over its seed corpus and the inputs that once crashed it: the fuzzers'
// findings stay fixed, under the sanitizers too (`scripts/test --sanitize`).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "fuzz/targets.hpp"
#include "tests/shared_data.hpp"

namespace hexpen::fuzz {
namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class FuzzCorpus : public ::testing::TestWithParam<NamedTarget> {};

TEST_P(FuzzCorpus, EveryInputRunsToTheEnd) {
  const auto& target = GetParam();
  int inputs = 0;
  for (const char* folder : {"fuzz/seeds/", "fuzz/regressions/"}) {
    const fs::path dir = test::source_path(std::string(folder) + std::string(target.name));
    if (!fs::is_directory(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      const auto data = bytes_of(entry.path());
      EXPECT_EQ(target.run(data.data(), data.size()), 0) << entry.path();
      ++inputs;
    }
  }
  // The empty input and one byte of each value.
  EXPECT_EQ(target.run(nullptr, 0), 0);
  for (int b = 0; b < 256; ++b) {
    const std::uint8_t byte = std::uint8_t(b);
    EXPECT_EQ(target.run(&byte, 1), 0);
  }
  RecordProperty("inputs", inputs);
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzCorpus, ::testing::ValuesIn(kTargets),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace hexpen::fuzz
