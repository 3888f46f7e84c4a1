#pragma once
// The database of seed 000 (Fig. 3) over one volume's medial object: every medial group, medial
// face (sheet) and medial curve is an entity with an ID, a bounding box and a centre, and the
// maps run both ways: a group to its faces and defining entities, a face to its group, curves
// and defining entities, a curve to its faces and defining entities; and from each B-rep
// entity ("surface 3", "curve 8") to the medial faces and curves it defines.
#include <array>
#include <map>
#include <string>
#include <vector>

#include "core/medial_object.hpp"

namespace hexpen::core {

struct MedialEntity {
  int id = 0;                        // 1-based within its kind and volume
  std::array<double, 6> bbox{};      // xmin, ymin, zmin, xmax, ymax, zmax
  Point3d centre{};
  std::vector<std::string> defining; // the B-rep entities that define it
};

struct MedialGroupRecord : MedialEntity {
  std::string kind;        // "two_manifold" or "non_manifold"
  std::vector<int> faces;  // medial face IDs
};

struct MedialFaceRecord : MedialEntity {
  bool flap = false;
  int group = 0;            // 0: a flap, in no group
  std::vector<int> curves;  // the medial curves around it
};

struct MedialCurveRecord : MedialEntity {
  int valence = 0;
  char junction = 0;        // 'M', 'N' or 0
  std::vector<int> faces;   // the medial faces around it
};

struct MedialDatabase {
  int volume_id = 0;
  std::vector<MedialGroupRecord> groups;  // groups[i].id == i + 1, and so on
  std::vector<MedialFaceRecord> faces;
  std::vector<MedialCurveRecord> curves;
  struct Defines {
    std::vector<int> faces, curves;
  };
  std::map<std::string, Defines> of_brep;  // B-rep entity -> the medial entities it defines
};

// Medial face i + 1 is summary.sheets[i], medial curve i + 1 summary.curves[i], group ids as
// summary.groups'.
MedialDatabase medial_database(const MedialSummary& summary);

}  // namespace hexpen::core
