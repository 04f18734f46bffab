// Narrow phase between two convex bodies (superquadrics or spheres): normal, overlap, contact
// point.
//
// Overlap is the penetration depth, the least translation that separates the bodies:
//
//   delta = min over unit u of  g(u) = h_i(u) + h_j(-u) - (x_j - x_i).u,
//
// with h the support functions (shapes/SupportFunction.hpp) and u pointing from i into j. Every
// u with g(u) < 0 is a separating axis, so a pair that does not touch is usually dismissed at
// the first evaluation from the warm start. For touching pairs g is minimised on the unit sphere
// by Newton steps in the tangent plane (the Hessian of g is the sum of the two bodies' curvature
// tensors at the support points, minus g), with a backtracking line search; where the Hessian
// is not positive definite, a scaled gradient step. At the optimum the support points p_i, p_j
// lie on one line along u, p_i - p_j = delta u; the contact point is their midpoint.
//
// Robustness: steps are bounded (half a radian), every step must lower g (Armijo), and if the
// iteration stalls it restarts from the centre line with gradient steps (the fallback). A pair
// that still fails is reported as unresolved and takes the best direction found.
#pragma once

#include "core/Types.hpp"
#include "shapes/Superquadric.hpp"

#include <cstddef>

namespace dem {

/// One body of a pair, in the world frame.
struct ContactBody {
    Vec3 x;                              ///< centre
    Mat3 rotation = Mat3::Identity();    ///< body to world
    const Superquadric* shape = nullptr; ///< nullptr: a sphere of `radius`
    double radius = 0.0;                 ///< sphere radius, or the shape's bounding radius
};

struct ShapeContactSettings {
    int maxIterations = 40;          ///< Newton iterations before the fallback
    int maxFallbackIterations = 400; ///< gradient iterations of the fallback
    /// convergence: Newton decrement and tangential residual below this fraction of the size
    double tolerance = 1e-12;
    /// When the Newton decrement is below this fraction of the size, the last step is taken on
    /// the quadratic model (g, direction and support points from the curvature) instead of
    /// being evaluated. The step x is then about sqrt(1e-10) ~ 1e-5 rad: g is off by O(|x|^3),
    /// the contact point by O(|x|^2), about 1e-10 of the size. 0 switches it off.
    double modelTolerance = 1e-10;
};

struct ShapeContact {
    bool touching = false;
    double overlap = 0.0;    ///< penetration depth (> 0 when touching; else an upper bound of -gap)
    Vec3 normal;             ///< unit, from j towards i (the sphere path's convention)
    Vec3 point;              ///< contact point, world frame
    int iterations = 0;      ///< evaluations of g used
    bool modelStep = false;  ///< the last Newton step was taken on the quadratic model
    bool fellBack = false;   ///< the Newton phase stalled and the fallback ran
    bool unresolved = false; ///< neither converged: the best direction found was used
};

/// Contact between i and j. `guess` is a unit direction from i into j to start from (the last
/// step's, for warm starts), or zero to start from the centre line.
ShapeContact shapeContact(const ContactBody& i, const ContactBody& j, const Vec3& guess,
                          const ShapeContactSettings& settings = {});

/// Most pairs shapeContacts takes at once.
constexpr std::size_t kShapeBatch = 16;

/// out[k] = shapeContact(i[k], j[k], guess[k], settings) for k < n <= kShapeBatch, the same to
/// the last bit, with the first evaluations of all pairs made together in vector lanes
/// (SupportLanes.hpp): in a bed, where most persisting contacts need no more, that is most of
/// the narrow phase's work.
void shapeContacts(const ContactBody* i, const ContactBody* j, const Vec3* guess, std::size_t n,
                   ShapeContact* out, const ShapeContactSettings& settings = {});

} // namespace dem
