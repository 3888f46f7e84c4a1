// kill -9 at random points of a real `hexpen run` session: every command the process reported
// done is in its journal, and replaying that journal rebuilds the model those commands made.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <thread>

#include "tests/app/run_hexpen.hpp"

namespace hexpen::test {
namespace {

namespace fs = std::filesystem;
constexpr int kCuts = 40;

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

int count_done(const std::string& output) {
  int done = 0;
  std::istringstream in(output);
  for (std::string l; std::getline(in, l);) done += l.rfind("webcut", 0) == 0 || l.rfind("brick", 0) == 0;
  return done;
}

// Starts `hexpen run JOURNAL --journal-out RECORDED`, waits until it has reported `after`
// commands done, kills it with SIGKILL `delay` later (somewhere inside a later command), and
// returns how many commands it had reported done on stdout by then.
int commands_done_before_kill(const fs::path& journal, const fs::path& recorded, int after,
                              std::chrono::microseconds delay) {
  int out[2];
  if (pipe(out) != 0) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(out[1], 1);
    close(out[0]);
    close(out[1]);
    const int devnull = open("/dev/null", O_WRONLY);
    dup2(devnull, 2);
    execl(HEXPEN_BINARY, HEXPEN_BINARY, "run", journal.c_str(), "--journal-out", recorded.c_str(), nullptr);
    _exit(127);
  }
  close(out[1]);
  std::string seen;
  char buf[4096];
  bool ended = false;
  while (count_done(seen) < after) {
    const ssize_t n = read(out[0], buf, sizeof buf);
    if (n <= 0) {
      ended = true;
      break;
    }
    seen.append(buf, std::size_t(n));
  }
  if (!ended) std::this_thread::sleep_for(delay);
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  // What it wrote before dying is in the pipe still: that was done too.
  for (ssize_t n; (n = read(out[0], buf, sizeof buf)) > 0;) seen.append(buf, std::size_t(n));
  close(out[0]);
  return count_done(seen);
}

TEST(CrashSafety, KillNineAtTwentyRandomPointsLosesNoCommandThatWasDone) {
  const fs::path dir = fs::temp_directory_path() / ("hexpen_crash_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path journal = dir / "session.jou";
  {
    std::ofstream j(journal);
    j << "brick x 100 y 60 z 40\n";
    for (int i = 0; i < kCuts; ++i) j << "webcut volume 1 with plane xplane offset " << 45 - 2.2 * i << "\n";
  }
  const auto commands = lines_of(journal);
  // How long a command takes, to put kill points inside commands as well as between them.
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run_hexpen("run '" + journal.string() + "' --journal-out '" + (dir / "full.jou").string() + "'").exit_code, 0);
  const auto total = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0);
  ASSERT_EQ(lines_of(dir / "full.jou"), commands);

  std::mt19937 rng(10);
  std::uniform_int_distribution<int> after(0, kCuts - 1);
  std::uniform_int_distribution<long long> within(0, 2 * total.count() / kCuts);
  int partial_sessions = 0;
  for (int k = 0; k < 20; ++k) {
    const fs::path recorded = dir / ("killed_" + std::to_string(k) + ".jou");
    const int done = commands_done_before_kill(journal, recorded, after(rng), std::chrono::microseconds(within(rng)));
    const auto kept = fs::exists(recorded) ? lines_of(recorded) : std::vector<std::string>{};
    // Nothing reported done is missing, and the journal holds the session's commands in order.
    EXPECT_GE(int(kept.size()), done) << "kill point " << k;
    ASSERT_LE(kept.size(), commands.size());
    for (std::size_t i = 0; i < kept.size(); ++i) EXPECT_EQ(kept[i], commands[i]) << "kill point " << k;
    partial_sessions += !kept.empty() && kept.size() < commands.size();
    if (kept.empty()) continue;
    // Reopening: the journal replays to the model of its commands (each cut adds one volume).
    const auto replay = run_hexpen("run --json '" + recorded.string() + "'");
    ASSERT_EQ(replay.exit_code, 0) << "kill point " << k;
    EXPECT_EQ(nlohmann::json::parse(replay.out)["volumes"].size(), kept.size()) << "kill point " << k;
  }
  RecordProperty("partial_sessions", partial_sessions);
  EXPECT_GE(partial_sessions, 15);  // most kill points fell inside the session
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hexpen::test
