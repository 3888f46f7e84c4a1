#pragma once
// Private to core/: transfinite interpolation (a Coons patch), the point a mapped face's grid puts
// at (u, v) of [0, 1]^2 from its four sides: `bottom` and `top` at u, `left` and `right` at v, and
// the corners c00, c10, c01, c11 (bottom's ends, then top's). The structured, triangle and disk
// schemes map with it.
#include <gp_XYZ.hxx>

namespace hexpen::core {

inline gp_XYZ transfinite(double u, double v, const gp_XYZ& bottom, const gp_XYZ& top, const gp_XYZ& left, const gp_XYZ& right,
                          const gp_XYZ& c00, const gp_XYZ& c10, const gp_XYZ& c01, const gp_XYZ& c11) {
  return (1 - v) * bottom + v * top + (1 - u) * left + u * right - ((1 - u) * (1 - v) * c00 + u * (1 - v) * c10 + (1 - u) * v * c01 + u * v * c11);
}

}  // namespace hexpen::core
