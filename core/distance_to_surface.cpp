#include "core/distance_to_surface.hpp"

#include <BRepAdaptor_Surface.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <Geom_Surface.hxx>
#include <gp_Cone.hxx>
#include <gp_Cylinder.hxx>
#include <gp_Pln.hxx>
#include <gp_Sphere.hxx>
#include <gp_Torus.hxx>

#include <algorithm>
#include <cmath>

namespace hexpen::core {
namespace {

// A point's distance along an axis and from it: (axial, radial).
std::pair<double, double> axial_radial(const gp_Ax1& axis, const gp_Pnt& p) {
  const gp_Vec v(axis.Location(), p);
  const double along = v.Dot(gp_Vec(axis.Direction()));
  return {along, std::sqrt(std::max(0.0, v.SquareMagnitude() - along * along))};
}

}  // namespace

double farthest_from_surface(const TopoDS_Face& face, const std::vector<gp_Pnt>& points) {
  const BRepAdaptor_Surface s(face, false);
  double farthest = 0;
  switch (s.GetType()) {
    case GeomAbs_Plane:
      for (const auto& p : points) farthest = std::max(farthest, s.Plane().Distance(p));
      return farthest;
    case GeomAbs_Cylinder:
      for (const auto& p : points) farthest = std::max(farthest, std::abs(axial_radial(s.Cylinder().Axis(), p).second - s.Cylinder().Radius()));
      return farthest;
    case GeomAbs_Sphere:
      for (const auto& p : points) farthest = std::max(farthest, std::abs(p.Distance(s.Sphere().Location()) - s.Sphere().Radius()));
      return farthest;
    case GeomAbs_Torus: {
      const gp_Torus t = s.Torus();
      for (const auto& p : points) {
        const auto [z, rho] = axial_radial(t.Axis(), p);
        farthest = std::max(farthest, std::abs(std::hypot(rho - t.MajorRadius(), z) - t.MinorRadius()));
      }
      return farthest;
    }
    case GeomAbs_Cone: {
      // In the half-plane through the axis, the cone is the line through (0, RefRadius) at the
      // semi-angle, and past the apex its mirror image.
      const gp_Cone c = s.Cone();
      const double a = c.SemiAngle();
      for (const auto& p : points) {
        const auto [z, rho] = axial_radial(c.Axis(), p);
        farthest = std::max(farthest, std::min(std::abs((rho - c.RefRadius()) * std::cos(a) - z * std::sin(a)),
                                               std::abs((rho + c.RefRadius()) * std::cos(a) + z * std::sin(a))));
      }
      return farthest;
    }
    default: {
      // One projector for all the points: its sampling of the surface is made once (per point,
      // it was most of the pump cover's check), over the face's parameters and half their span
      // again each way (a whole turn round a periodic direction). Bounded, it can only find a
      // foot farther than the nearest: a point it finds farther than the farthest so far is
      // projected again without bounds (a point past a half cylinder's seam, 5 off within
      // them: i07o_m7's holes).
      const Handle(Geom_Surface) surface = BRep_Tool::Surface(face);
      double u0 = 0, u1 = 0, v0 = 0, v1 = 0, su0 = 0, su1 = 0, sv0 = 0, sv1 = 0;
      BRepTools::UVBounds(face, u0, u1, v0, v1);
      surface->Bounds(su0, su1, sv0, sv1);
      auto widened = [](double a, double b, double lowest, double highest, bool periodic, double period) {
        if (periodic) return std::pair{(a + b) / 2 - period / 2, (a + b) / 2 + period / 2};
        return std::pair{std::max(lowest, a - (b - a) / 2), std::min(highest, b + (b - a) / 2)};
      };
      const auto [ua, ub] = widened(u0, u1, su0, su1, surface->IsUPeriodic(), surface->IsUPeriodic() ? surface->UPeriod() : 0);
      const auto [va, vb] = widened(v0, v1, sv0, sv1, surface->IsVPeriodic(), surface->IsVPeriodic() ? surface->VPeriod() : 0);
      GeomAPI_ProjectPointOnSurf bounded, anywhere;
      bounded.Init(surface, ua, ub, va, vb);
      for (const auto& p : points) {
        bounded.Perform(p);
        if (bounded.NbPoints() > 0 && bounded.LowerDistance() <= farthest) continue;
        anywhere.Init(p, surface);
        if (anywhere.NbPoints() > 0) farthest = std::max(farthest, anywhere.LowerDistance());
      }
      return farthest;
    }
  }
}

}  // namespace hexpen::core
