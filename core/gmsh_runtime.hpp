#pragma once
// Private to core/: Gmsh keeps one global state. Everything that calls it holds this lock, and
// the first caller initialises it (quiet, one thread, errors thrown rather than printed).
#include <mutex>

namespace hexpen::core {

std::unique_lock<std::mutex> lock_gmsh();

}  // namespace hexpen::core
