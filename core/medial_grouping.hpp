#pragma once
// Sweepable regions on the medial object (seed 000, section 4), from its topology alone:
//  1. two-manifold grouping (Algorithm 1): breadth first from the largest trimmed sheet across
//     valence-2 curves to the trimmed sheets beyond;
//  2. non-manifold grouping (Algorithm 2): around a junction of trimmed valence three or more,
//     the groups of its four-sided sheets join into one, swept along the junction;
//  3. junction kinds: N inside a non-manifold group, M between different groups.
// Fills summary.groups (without sweep directions: those need the B-rep), summary.junctions
// and each sheet's `sides`.
#include <map>
#include <optional>

#include "core/medial_object.hpp"

namespace hexpen::core {

// What a B-rep surface runs along, for joining the sheets round a feature: a plane runs along
// every direction square to its outward normal, a cylinder along its axis, others along none.
struct SurfaceRun {
  enum class Kind { Plane, Cylinder, Other } kind = Kind::Other;
  std::array<double, 3> direction{};  // the plane's outward normal, the cylinder's axis
};
using SurfaceRuns = std::map<std::string, SurfaceRun>;  // by "surface N"

// `runs`: besides the trimmed MO's own valence-2 curves (a smooth edge, Fig. 7b), two trimmed
// sheets meeting where only flaps meet them too (a valence-2 curve of the trimmed MO, Fig. 9h)
// are one region when every surface that defines them runs along one direction: the sheets
// round a hole, all along its axis. Such a group is swept along that direction, from the planar
// surfaces around it that face back to those that face along it (the hole's ends). Without
// `runs` (topology alone), only the trimmed MO's own valence-2 curves join.
void group_medial_sheets(MedialSummary& summary, const SurfaceRuns& runs = {});

// The one direction every named surface runs along, if there is one (unit, sign arbitrary).
std::optional<std::array<double, 3>> common_run(const SurfaceRuns& runs, const std::vector<std::string>& surfaces);

// The linking faces of a group whose sources and targets are known: the surfaces that define
// the junction curves around its sheets (and, swept along a junction, its sheets' own), other
// than the sources and targets. A box's centre sheet: its four sides.
std::vector<std::string> linking_faces(const MedialSummary& summary, const MedialGroup& group);

}  // namespace hexpen::core
