#pragma once
// Where the third-party data of ../shared/data lives, and the skip for when it does not.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace hexpen::test {

inline std::string shared_data(const std::string& relative) {
  return (std::filesystem::path(HEXPEN_SHARED_DATA) / relative).string();
}

inline std::string source_path(const std::string& relative) {
  return (std::filesystem::path(HEXPEN_SOURCE_DIR) / relative).string();
}

// The whole of a file, "" when it cannot be read.
inline std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace hexpen::test

// Skips the current test with a clear message when a ../shared/data path is missing.
#define HEXPEN_REQUIRE_SHARED(path)                                                     \
  do {                                                                                  \
    if (!std::filesystem::exists(path))                                                 \
      GTEST_SKIP() << "needs ../shared/data (not found: " << (path) << ")";             \
  } while (0)
