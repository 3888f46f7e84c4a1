#include "core/gmsh_runtime.hpp"

#include <gmsh.h>

namespace hexpen::core {

std::unique_lock<std::mutex> lock_gmsh() {
  static std::mutex m;
  std::unique_lock lock(m);
  static bool ready = false;
  if (!ready) {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.NumThreads", 1);
    ready = true;
  }
  return lock;
}

}  // namespace hexpen::core
