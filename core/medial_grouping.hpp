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

}  // namespace hexpen::core
