#pragma once
// Writes the medial object of each volume as VTK PolyData (.vtp, XML, ASCII) for ParaView:
// sheets as triangles, junction curves and touching sites as lines. Cell data: `volume`,
// `group` (the sweepable group of a sheet or 0), `part` (0 trimmed sheet, 1 flap, 2 junction
// curve, 3 M-junction, 4 N-junction, 5 touching site of an M-junction: an ideal cutting position).
#include <string>
#include <vector>

#include "core/cut_suggestions.hpp"
#include "core/medial_object.hpp"

namespace hexpen::core {

// Throws ModelError naming the path when it cannot be written.
void write_medial_vtp(const std::vector<MedialSummary>& volumes, const std::vector<CutSuggestion>& cuts,
                      const std::string& path);

}  // namespace hexpen::core
