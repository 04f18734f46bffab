// One evaluation of the narrow phase's objective for many pairs at once, in vector lanes.
//
// The narrow phase (ShapeContact.hpp) evaluates, for a unit direction u from body i into body j,
//
//   g(u) = h_i(u) + h_j(-u) - (x_j - x_i).u
//
// with both support points and the curvature of both bodies on the tangent plane of u. For a
// superquadric the support function needs three powers per body (SupportFunction.hpp), and these
// are most of a contact's cost. Here the pairs are laid out as structure-of-arrays and evaluated
// lane by lane in loops the compiler vectorises, with the branch-free powers of
// core/VectorMath.hpp: in a bed, where almost every persisting contact is settled by this first
// evaluation, that is most of the narrow phase.
//
// A lane holds a sphere or a one-exponent superquadric (n1 = n2) per body; the two-exponent
// form keeps the scalar support function (laneable()). The first evaluation of every such pair
// goes through here, even a pair that comes alone, so a contact does not depend on which others
// shared its batch; the later evaluations of the Newton iteration, which come one at a time,
// take the scalar support functions (cheaper alone than a padded vector).
//
// Compiled for any x86-64, AVX2 and AVX-512 (the widest the CPU has is taken); as in
// sim/BatchedSphereSweep.hpp the three give the same bits. The lanes compute both sides of
// every choice and select; no lane divides by zero or overflows, whatever its inputs, so that
// OpenFOAM's floating-point traps (demFoam) never fire on a lane that is thrown away.
#pragma once

#include "contact/ShapeContact.hpp"

#include <cstddef>

namespace dem {

/// Inputs and results of up to kLanes evaluations, one per lane.
struct alignas(64) SupportLanes {
    static constexpr std::size_t kLanes = kShapeBatch;
    /// one body of each lane: a sphere (radius > 0 and no axes) or a one-exponent superquadric
    struct Body {
        double R[9][kLanes];   ///< body-to-world rotation, row-major
        double ax[3][kLanes];  ///< half-axes a, b, c
        double n[kLanes];      ///< the exponent (2 for a sphere)
        double sphere[kLanes]; ///< radius of a sphere, 0 for a superquadric
        double bound[kLanes];  ///< bounding radius
    };
    // inputs
    /// unit direction from i into j; with `start`, the search's start direction as given (the
    /// last step's normal, of any length, or zero: the centre line), made unit in the lanes
    /// first, and the unit direction used on output
    double u[3][kLanes];
    bool start = false;
    double d[3][kLanes]; ///< x_j - x_i
    double size[kLanes]; ///< the sum of the bounding radii (the scale of the tolerances)
    // the narrow phase's tolerances (ShapeContactSettings), fractions of the size
    double tolerance = 1e-12, modelTolerance = 1e-10;
    Body body[2]; ///< i (evaluated along u) and j (along -u)
    // results, as ShapeContact.cpp's Trial holds them
    double g[kLanes];
    double p[2][3][kLanes]; ///< support points of i and j, relative to their centres (world)
    double t[2][3][kLanes]; ///< tangent basis t1, t2 at u
    double h[3][kLanes];    ///< t_a . (H_i(u) + H_j(-u)) t_b: 11, 12, 22
    double hi[3][kLanes];   ///< body i's part of them
    // the first step of the narrow phase's Newton iteration, taken from this evaluation
    // (ShapeContact.cpp's Search::newton, its first pass): kGoOn, or how the search ends here
    static constexpr double kGoOn = 0, kSettled = 1, kModelStep = 2, kBoundApart = 3;
    /// kBoundApart: apart by bounds of the supports (no evaluation was needed); kSettled: apart
    /// (g < 0) or converged at u; kModelStep: see below
    double outcome[kLanes];
    /// g at u on bounds of the supports (the least of each body's bounding box and sphere): an
    /// upper bound of g, so the pair is apart where it is negative
    double outer[kLanes];
    double uEnd[3][kLanes];    ///< kModelStep: the direction after the step on the quadratic model
    double gEnd[kLanes];       ///< and g there
    double pEnd[2][3][kLanes]; ///< and the support points slid along
};

/// Whether a superquadric can take a lane (one exponent, n1 = n2).
inline bool laneable(const Superquadric& s) {
    return s.n1 == s.n2;
}

/// Whether body b can take a lane (a sphere or a one-exponent superquadric).
inline bool laneable(const ContactBody& b) {
    return !b.shape || laneable(*b.shape);
}

/// Puts body b (side 0: i, 1: j) into lane k.
inline void setLaneBody(SupportLanes& lanes, int side, std::size_t k, const ContactBody& b) {
    SupportLanes::Body& L = lanes.body[side];
    if (b.shape) {
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                L.R[3 * r + c][k] = b.rotation(r, c);
        for (int a = 0; a < 3; ++a)
            L.ax[a][k] = b.shape->halfAxes[a];
        L.n[k] = b.shape->n1;
        L.sphere[k] = 0.0;
        L.bound[k] = b.radius;
    } else {
        // a sphere's lane still runs the superquadric arithmetic (then thrown away): give it a
        // harmless one, the sphere itself (n = 2)
        for (int r = 0; r < 9; ++r)
            L.R[r][k] = r % 4 == 0 ? 1.0 : 0.0;
        for (int a = 0; a < 3; ++a)
            L.ax[a][k] = b.radius;
        L.n[k] = 2.0;
        L.sphere[k] = b.radius;
        L.bound[k] = b.radius;
    }
}

/// Support points of one-exponent superquadrics (n1 = n2), each along its own direction, one
/// per lane: what a flat wall needs of a body (walls/Wall.hpp). Same arithmetic as the narrow
/// phase's lanes, so the same bits in every instruction set and for any number of lanes.
struct alignas(64) SupportPointLanes {
    static constexpr std::size_t kLanes = kShapeBatch;
    double R[9][kLanes];  ///< body-to-world rotation, row-major
    double ax[3][kLanes]; ///< half-axes a, b, c
    double n[kLanes];     ///< the exponent
    double d[3][kLanes];  ///< unit direction, world frame
    double p[3][kLanes];  ///< result: the support point relative to the centre, world frame
    double h[kLanes];     ///< result: the support function (how far the body reaches along d)

    /// Puts the body (shape, rotation) and the direction d into lane k.
    void set(std::size_t k, const Superquadric& s, const Mat3& rotation, const Vec3& dir) {
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                R[3 * r + c][k] = rotation(r, c);
        for (int a = 0; a < 3; ++a)
            ax[a][k] = s.halfAxes[a], d[a][k] = dir[a];
        n[k] = s.n1;
    }
    Vec3 point(std::size_t k) const { return {p[0][k], p[1][k], p[2][k]}; }
};

/// Evaluates lanes [0, n), 0 < n <= kLanes (padded as evaluateSupportLanes).
void evaluateSupportPoints(SupportPointLanes& lanes, std::size_t n);

/// Evaluates lanes [0, n), 0 < n <= kLanes. Lanes from n up to the next multiple of 4 are
/// overwritten with copies of lane 0 and evaluated too (whole vectors only).
void evaluateSupportLanes(SupportLanes& lanes, std::size_t n);

} // namespace dem
