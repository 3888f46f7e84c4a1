#include "core/on_threads.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>

namespace hexpen::core {
namespace {

TEST(OnThreads, RunsEveryPartOnce) {
  std::vector<std::atomic<int>> runs(3);
  on_threads(3, [&](unsigned part) { ++runs[part]; });
  for (const auto& r : runs) EXPECT_EQ(r.load(), 1);
}

TEST(OnThreads, AnExceptionOnAThreadIsThrownToTheCallerOnceAllHaveEnded) {
  std::atomic<int> ended{0};
  EXPECT_THROW(on_threads(2,
                          [&](unsigned part) {
                            ++ended;
                            if (part == 1) throw std::runtime_error("bad surface");
                          }),
               std::runtime_error);
  EXPECT_EQ(ended.load(), 2);
}

TEST(OnThreads, ZeroThreadsMeansEveryCoreUpToTwo) {
  EXPECT_GE(thread_parts(0), 1u);
  EXPECT_LE(thread_parts(0), 2u);
  EXPECT_EQ(thread_parts(3), 3u);
}

}  // namespace
}  // namespace hexpen::core
