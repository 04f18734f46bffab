// The support function of a superquadric with its first and second derivatives.
//
// For a convex body S the support function h(d) = max over x in S of x.d tells how far S reaches
// along d. Its gradient is the support point (the surface point whose outward normal is d) and its
// Hessian is the surface's radius-of-curvature tensor there: how fast the support point slides as
// the direction turns. Contact between convex bodies is found from these three (see
// contact/ShapeContact.hpp), so nothing else of a shape is needed there.
//
// For the superquadric of Superquadric.hpp, h is a nested dual norm of the scaled direction
// z = (a dx, b dy, c dz): h = || ( ||(z1, z2)||_q2 , z3 ) ||_q1 with q = n / (n - 1), which gives
// all three in closed form.
#pragma once

#include "core/Types.hpp"
#include "shapes/Superquadric.hpp"

namespace dem {

struct SupportValue {
    double h = 0.0; ///< support function at the unit direction, m
    Vec3 point;     ///< support point (gradient of h), relative to the centre, m
    Mat3 hessian;   ///< second derivative of h (symmetric, >= 0; the direction is in its kernel), m
};

/// Body-frame support function of s along the unit direction d.
SupportValue superquadricSupport(const Superquadric& s, const Vec3& d);

/// The support function of a one-exponent superquadric (n1 = n2) in the form the narrow phase
/// uses: its Hessian is k (diag(diagonal) - point point^T), a diagonal less a rank-one term, so
/// the curvature along a few directions costs a few dot products instead of a 3 x 3 matrix.
struct SupportForm {
    double h = 0.0; ///< support function at the unit direction, m
    Vec3 point;     ///< support point, body frame, m
    Vec3 diagonal;  ///< a_i^2 (w_i/h)^(q-2), m^2 (capped at kFlatCurvatureRatio a_i^2)
    double k = 0.0; ///< (q - 1) / h, 1/m
};

/// Body-frame support of a one-exponent superquadric along the unit direction d.
SupportForm oneExponentSupportForm(const Superquadric& s, const Vec3& d);

/// The support point alone (body frame), for either form: what a flat wall needs.
Vec3 superquadricSupportPoint(const Superquadric& s, const Vec3& d);

/// An upper bound of the support function along the unit direction d (body frame) with no
/// powers: the bounding box's, a|d_x| + b|d_y| + c|d_z| (the shape lies inside its box).
inline double boxSupport(const Superquadric& s, const Vec3& d) {
    return s.halfAxes.cwiseProduct(d).cwiseAbs().sum();
}

/// Same for a sphere of radius r: h = r, point = r d, hessian = r (I - d d^T).
SupportValue sphereSupport(double r, const Vec3& d);

/// Radius of curvature beyond which a surface counts as flat. Flat faces of blocky shapes give
/// unbounded curvature radii at their face normals; the Hessian is capped at this many bounding
/// sizes instead, which keeps every number finite and changes nothing measurable.
constexpr double kFlatCurvatureRatio = 1e12;

} // namespace dem
