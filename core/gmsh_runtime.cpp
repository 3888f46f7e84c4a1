#include "core/gmsh_runtime.hpp"

#include <gmsh.h>

namespace hexpen::core {

namespace {

void start_gmsh() {
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::option::setNumber("General.NumThreads", 1);
}

}  // namespace

std::unique_lock<std::mutex> lock_gmsh() {
  static std::mutex m;
  std::unique_lock lock(m);
  static bool ready = false;
  if (!ready) {
    start_gmsh();
    ready = true;
  }
  return lock;
}

void restart_gmsh(const std::unique_lock<std::mutex>&) {
  gmsh::finalize();
  start_gmsh();
}

}  // namespace hexpen::core
