#pragma once
// Private to core/: the outward normal of a planar face.
#include <TopoDS_Face.hxx>
#include <gp_Dir.hxx>

#include <optional>

namespace hexpen::core {

// The normal the face's material is behind, or nothing for a face that is not planar. A plane's
// axis is its surface normal only when its frame is right-handed: planes that OpenCASCADE turns
// out of a line (a revolved profile) or that STEP places left-handed have the normal opposite
// to their axis, and the face's orientation flips it again.
std::optional<gp_Dir> planar_outward_normal(const TopoDS_Face& face);

}  // namespace hexpen::core
