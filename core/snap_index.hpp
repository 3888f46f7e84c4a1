#pragma once
// The model's curves as snap candidates, found near a stroke by their bounding boxes (OCCT's
// Bnd_BoundSortBox), so that snapping looks at the few curves near the stroke, not at every
// curve of the model. Built once per model state (the pen session rebuilds it after a command).
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "core/model.hpp"

namespace hexpen::core {

struct SnapCurve {
  enum class Kind { Line, Circle, Other };  // Other: B-splines, ellipses and the rest
  int id = 0;             // the curve's ID
  Kind kind = Kind::Other;
  std::array<double, 3> a{}, b{};  // its end points (a closed curve: the same point)
  int vertex_a = 0, vertex_b = 0;  // their vertex IDs
  // Circle (whole or arc): centre, unit axis and radius.
  std::array<double, 3> centre{}, axis{};
  double radius = 0;
  // Other (B-spline, ellipse...): points along it, evenly in its parameter, from a to b.
  std::vector<std::array<double, 3>> samples;
};

class SnapIndex {
 public:
  explicit SnapIndex(const Model& model);
  ~SnapIndex();
  SnapIndex(SnapIndex&&) noexcept;
  SnapIndex& operator=(SnapIndex&&) noexcept;

  // The curves whose boxes meet the box of `points` grown by `margin` on every side.
  std::vector<const SnapCurve*> near(const std::vector<std::array<double, 3>>& points, double margin) const;
  std::size_t size() const { return curves_.size(); }
  // A volume's bounding box (xmin, ymin, zmin, xmax, ymax, zmax); nullopt for an unknown ID.
  std::optional<std::array<double, 6>> volume_box(int volume_id) const;

 private:
  struct Boxes;
  std::vector<SnapCurve> curves_;
  std::map<int, std::array<double, 6>> volume_boxes_;
  std::unique_ptr<Boxes> boxes_;
};

}  // namespace hexpen::core
