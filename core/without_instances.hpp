#pragma once
// Private to core/: a shape in which no face, edge or vertex is an instance of another.
// OpenCASCADE lets one face (its TShape) appear twice under two locations: the disk of
// ../shared's mal_ecrou.brep is one face, placed at z = 30 and, moved by 20, at z = 50, with one
// circle for both rims; a STEP assembly may place one part twice. Everything in core/ that keys
// faces and curves by their TShape (the mesher's meshes and intervals) would take the two for
// one: the disk cut in four, a slab's end took the mesh of the face 20 away.
#include <TopoDS_Shape.hxx>

namespace hexpen::core {

// `shape` as it is when nothing in it is instanced; else its solids, each instanced one rebuilt:
// a solid instancing its own faces or curves from copies of its faces, sewn; a solid placing
// what an earlier one holds, copied.
TopoDS_Shape without_instances(const TopoDS_Shape& shape);

}  // namespace hexpen::core
