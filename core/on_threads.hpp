#pragma once
// Private to core/: a fixed share-out of work among a few threads, for the medial object's
// passes (each part's results kept apart and merged in a fixed order, so the result does not
// depend on how many threads ran).
#include <algorithm>
#include <exception>
#include <thread>
#include <vector>

namespace hexpen::core {

// How many parts to share work into: `threads`, or for 0 every core, at most two (the machine
// the targets are set for).
inline unsigned thread_parts(unsigned threads) {
  return threads > 0 ? threads : std::clamp(std::thread::hardware_concurrency(), 1u, 2u);
}

// Runs work(0) .. work(parts - 1), each part but the first on a thread of its own. An exception
// from any part (OpenCASCADE's on a bad surface, say) is thrown here once all have ended, the
// first part's first, instead of ending the process from a thread.
template <class Work>
void on_threads(unsigned parts, Work&& work) {
  std::vector<std::exception_ptr> failed(std::max(parts, 1u));
  auto guarded = [&](unsigned p) {
    try {
      work(p);
    } catch (...) {
      failed[p] = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  for (unsigned p = 1; p < parts; ++p) threads.emplace_back(guarded, p);
  guarded(0u);
  for (auto& t : threads) t.join();
  for (const auto& e : failed)
    if (e) std::rethrow_exception(e);
}

}  // namespace hexpen::core
