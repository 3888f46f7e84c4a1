#pragma once
// Runs the real `hexpen` binary and captures what it prints and its exit code.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace hexpen::test {

struct RunResult {
  int exit_code = -1;
  std::string out;  // stdout and stderr together when merge_stderr
};

inline RunResult run_hexpen(const std::string& args, bool merge_stderr = false) {
  std::string cmd = std::string("'") + HEXPEN_BINARY + "' " + args + (merge_stderr ? " 2>&1" : " 2>/dev/null");
  RunResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), pipe)) r.out.append(buf.data(), n);
  int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace hexpen::test
