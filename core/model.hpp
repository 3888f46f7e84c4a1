#pragma once
// The solid being decomposed: a set of volumes with stable integer IDs for volumes, surfaces,
// curves and vertices (Cubit's vocabulary). OpenCASCADE stays behind the pimpl so this header
// is cheap to include; code inside core/ that needs the shapes includes "core/model_impl.hpp".
#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace hexpen::core {

// A model that cannot be read, written or changed: the message names the file or entity.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ModelSummary {
  int volumes = 0, surfaces = 0, curves = 0, vertices = 0;
  double volume = 0;                  // mm^3, sum over volumes
  double area = 0;                    // mm^2, sum over distinct surfaces
  std::array<double, 6> bbox{};       // xmin ymin zmin xmax ymax zmax
};

struct VolumeInfo {
  int id = 0;
  double volume = 0;
  int surfaces = 0;
  std::array<double, 3> centroid{};
};

// How the volumes' surfaces are shared: a surface bounding two volumes is merged (one mesh).
struct TopologyReport {
  int shared_surfaces = 0;    // bound exactly two volumes
  int free_surfaces = 0;      // bound exactly one volume
  int nonmanifold_surfaces = 0;  // bound three or more
};

class Model {
 public:
  struct Impl;

  Model();
  explicit Model(std::unique_ptr<Impl> impl);
  ~Model();
  Model(const Model&);             // cheap: OpenCASCADE shapes are shared, never mutated
  Model& operator=(const Model&);
  Model(Model&&) noexcept;
  Model& operator=(Model&&) noexcept;

  bool empty() const;
  ModelSummary summary() const;
  // mm^3; cheap once measured (measures are cached per solid). `verified` cross-checks
  // OpenCASCADE's integral against a triangulation (slower; see core/solid_volume.hpp).
  double total_volume(bool verified = false) const;
  // How far total_volume() can move without any material being lost: each surface may lie
  // anywhere within its OpenCASCADE tolerance, so the sum of tolerance x area.
  double volume_tolerance() const;
  std::vector<VolumeInfo> volumes() const;  // by increasing id
  std::vector<int> volume_ids() const;
  TopologyReport topology() const;
  // Pairs of free surfaces of different volumes that lie on each other without being one
  // surface: the mesh would not be conformal there. Imprint and merge remove them. Costs a
  // distance query per pair of nearby surfaces.
  int unmerged_overlaps() const;

  Impl& impl() { return *impl_; }
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace hexpen::core
