#pragma once
// Private to core/: Gmsh keeps one global state. Everything that calls it holds this lock, and
// the first caller initialises it (quiet, one thread, errors thrown rather than printed).
#include <mutex>

namespace hexpen::core {

std::unique_lock<std::mutex> lock_gmsh();

// After Gmsh failed to read a file: a fresh Gmsh (with the lock held), since the failed read
// leaves state behind that makes the next surface mesh come out empty.
void restart_gmsh(const std::unique_lock<std::mutex>& lock);

}  // namespace hexpen::core
