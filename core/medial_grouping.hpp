#pragma once
// Sweepable regions on the medial object (seed 000, section 4), from its topology alone:
//  1. two-manifold grouping (Algorithm 1): breadth first from the largest trimmed sheet across
//     valence-2 curves to the trimmed sheets beyond;
//  2. non-manifold grouping (Algorithm 2): around a junction of trimmed valence three or more,
//     the groups of its four-sided sheets join into one, swept along the junction;
//  3. junction kinds: N inside a non-manifold group, M between different groups.
// Fills summary.groups (without sweep directions: those need the B-rep), summary.junctions
// and each sheet's `sides`.
#include "core/medial_object.hpp"

namespace hexpen::core {

void group_medial_sheets(MedialSummary& summary);

// The linking faces of a group whose sources and targets are known: the surfaces that define
// the junction curves around its sheets (and, swept along a junction, its sheets' own), other
// than the sources and targets. A box's centre sheet: its four sides.
std::vector<std::string> linking_faces(const MedialSummary& summary, const MedialGroup& group);

}  // namespace hexpen::core
