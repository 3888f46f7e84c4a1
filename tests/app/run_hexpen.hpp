#pragma once
// Runs the real `hexpen` binary (or another program) and captures what it prints and its exit code.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace hexpen::test {

struct RunResult {
  int exit_code = -1;
  std::string out;  // stdout and stderr together when merge_stderr
};

// Runs a program (a shell command line).
inline RunResult run_program(const std::string& program, const std::string& args, bool merge_stderr = false) {
  std::string cmd = "'" + program + "' " + args + (merge_stderr ? " 2>&1" : " 2>/dev/null");
  RunResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), pipe)) r.out.append(buf.data(), n);
  int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline RunResult run_hexpen(const std::string& args, bool merge_stderr = false) {
  return run_program(HEXPEN_BINARY, args, merge_stderr);
}

}  // namespace hexpen::test
