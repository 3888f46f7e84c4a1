#include "core/volume_check.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hexpen::core {

void check_volume_conserved(const Model& before, const Model& after, const std::string& operation) {
  const ModelSummary was = before.summary(), now = after.summary();
  const double a = was.volume, b = now.volume;
  const double rel = std::abs(b - a) / std::max(std::abs(a), 1e-300);
  const double allowed = std::max({kVolumeRelativeTolerance * std::abs(a), was.volume_tolerance,
                                   now.volume_tolerance});
  if (std::abs(b - a) > allowed) {
    std::ostringstream msg;
    msg << operation << " changed the total volume from " << a << " to " << b
        << " (relative " << rel << ", more than the surfaces' tolerances allow): refused";
    throw ModelError(msg.str());
  }
}

}  // namespace hexpen::core
