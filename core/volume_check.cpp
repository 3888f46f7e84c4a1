#include "core/volume_check.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hexpen::core {

void check_volume_conserved(const Model& before, const Model& after, const std::string& operation) {
  double a = before.total_volume(), b = after.total_volume();
  if (std::abs(b - a) <= kVolumeRelativeTolerance * std::abs(a)) return;
  // The fast figures disagree: verify them before refusing (solid_volume.hpp).
  a = before.total_volume(/*verified=*/true), b = after.total_volume(/*verified=*/true);
  const double rel = std::abs(b - a) / std::max(std::abs(a), 1e-300);
  const double allowed = std::max({kVolumeRelativeTolerance * std::abs(a),
                                   before.volume_tolerance(), after.volume_tolerance()});
  if (std::abs(b - a) > allowed) {
    std::ostringstream msg;
    msg << operation << " changed the total volume from " << a << " to " << b
        << " (relative " << rel << ", more than the surfaces' tolerances allow): refused";
    throw ModelError(msg.str());
  }
}

}  // namespace hexpen::core
