#pragma once
// An orbit camera: looks at a target from a distance along yaw/pitch, as CAD viewers do.
// Turns screen pixels into rays for picking and drawing on the model.
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hexpen::pen {

struct Ray {
  Eigen::Vector3d origin;
  Eigen::Vector3d direction;  // unit length
};

class Camera {
 public:
  Eigen::Vector3d target{0, 0, 0};
  double distance = 100;      // from target to eye
  double yaw_deg = 30;        // about +z; 0 puts the eye on the -y side looking along +y
  double pitch_deg = 25;      // above the xy plane
  double fov_y_deg = 35;
  double aspect = 4.0 / 3.0;  // width / height

  Eigen::Vector3d eye() const;
  Eigen::Matrix4d view() const;
  Eigen::Matrix4d projection() const;
  // Frames an axis-aligned box so that all of it is in view.
  void fit(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);
  // Ray from the eye through pixel (px, py), origin top-left, in a width x height viewport.
  Ray ray_through(double px, double py, int width, int height) const;
  // Pixel of a world point (x right, y down), and its depth in 0..1; inverse of ray_through.
  Eigen::Vector3d project(const Eigen::Vector3d& world, int width, int height) const;

  // Navigation, as the viewer's mouse and pen buttons drive it. A drag of (dx, dy) pixels:
  // orbit turns 0.4 degrees per pixel (pitch kept within +-89.9); pan moves the target so the
  // point under the cursor follows it; zoom divides the distance by `factor`.
  void orbit(double dx_px, double dy_px);
  void pan(double dx_px, double dy_px, int height);
  void zoom(double factor);

  double near_plane() const { return distance * 0.01; }
  double far_plane() const { return distance * 10; }
};

// The orbit angles of a named view: "iso" (the default), "top" looking down -z, "front"
// looking along +y. Unknown names are the iso view.
struct ViewAngles {
  double yaw_deg = 30, pitch_deg = 25;
};
ViewAngles view_angles(const std::string& view);

// That view framing the box, for a window of the given aspect.
Camera framed_view(const std::string& view, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double aspect);

}  // namespace hexpen::pen
