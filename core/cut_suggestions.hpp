#pragma once
// Ideal cutting positions (seed 000, section 5.3): each M-junction splits two sweepable groups,
// and where its balls touch the boundary (its touching sites) is where the cut between them
// should go, through those sites and square to the boundary there. Each suggestion comes with
// journal commands that make such a cut, best first:
//  - a touching site on a concave B-rep curve: the sheets extended from the surfaces meeting at
//    that curve (square to the opposite boundary, as a meshing expert would cut);
//  - otherwise, where no B-rep entity lies (the virtual-volume case): through the touching
//    curves on the two most opposed surfaces, by a plane when they lie in one, else a loft.
// And one more kind, where two regions meet on a sheet rather than at a junction: a trimmed
// sheet between two cylinders with different axes (two holes at right angles) separates
// material swept along one axis from material swept along the other: the cut follows the
// sheet, by the plane through its centre parallel to both axes, between the holes.
#include <string>
#include <vector>

#include "core/medial_object.hpp"

namespace hexpen::core {

struct TouchingSite {
  std::string entity;           // "surface 3", or "curve 8" for a concave B-rep curve
  std::vector<Point3d> points;  // where the junction's balls touch it, in order along the junction
                                // (a moving average of the boundary samples there)
};

struct CutSuggestion {
  int volume_id = 0;
  std::string kind = "m_junction";  // or "separating_sheet"
  int curve = -1;           // the M-junction: index into MedialSummary::curves
  int sheet = -1;           // the separating sheet: index into MedialSummary::sheets
  std::vector<int> groups;  // the groups it splits
  std::vector<Point3d> junction;  // the M-junction's polyline
  std::vector<TouchingSite> sites;
  std::vector<std::string> commands;  // journal commands that cut there, best first
};

// One suggestion per separating sheet (between holes whose axes cross), then one per
// M-junction of the volume, the longest junctions first.
std::vector<CutSuggestion> suggest_cuts(const Model& model, const MedialSummary& summary);

}  // namespace hexpen::core
