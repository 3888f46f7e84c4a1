#pragma once
// The solid being decomposed. OpenCASCADE stays behind the pimpl so this header is cheap to
// include; code inside core/ that needs the shape includes "core/model_impl.hpp".
#include <array>
#include <memory>
#include <stdexcept>
#include <string>

namespace hexpen::core {

// A model that cannot be read, written or changed: the message names the file or entity.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ModelSummary {
  int volumes = 0, surfaces = 0, curves = 0, vertices = 0;
  double volume = 0;                  // mm^3, sum over solids
  double area = 0;                    // mm^2, sum over faces
  std::array<double, 6> bbox{};       // xmin ymin zmin xmax ymax zmax
};

class Model {
 public:
  struct Impl;

  Model();
  explicit Model(std::unique_ptr<Impl> impl);
  ~Model();
  Model(Model&&) noexcept;
  Model& operator=(Model&&) noexcept;

  bool empty() const;
  ModelSummary summary() const;

  Impl& impl() { return *impl_; }
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace hexpen::core
