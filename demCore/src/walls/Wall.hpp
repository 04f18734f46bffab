// The wall contract. A wall reports, for a batch of particles, every place where one touches it;
// the driver then applies the pair's contact law with the wall as an infinitely heavy partner.
// The batch interface leaves room for triangle meshes that do their own spatial search.
#pragma once

#include "particles/ParticleStore.hpp"
#include "shapes/SupportFunction.hpp"
#include "walls/Motion.hpp"

#include <memory>
#include <string>
#include <vector>

namespace dem {

/// One particle touching one element (face, shell, cap, triangle) of a wall.
struct WallTouch {
    std::uint32_t particle = 0;
    std::int32_t element = 0; ///< which face or triangle: part of the history key
    Vec3 normal;              ///< unit, from the wall into the particle
    double overlap = 0.0;     ///< negative: a gap (only reported when a margin is asked for)
    double effRadius = 0.0;   ///< curvature-corrected radius for Hertz (r for flat faces)
    Vec3 point;               ///< contact point, the middle of the overlap (world)
    /// The area piece its loads are booked on (wall stresses): the triangle of a mesh touched
    /// at a face, edge or vertex; -1: the element itself (flat faces, shells).
    std::int32_t facet = -1;
};

/// An element near a candidate particle, and how far it was from the particle's centre when
/// the candidates were found (rounded down: never more than the true distance).
struct NearElement {
    std::int32_t element = 0;
    float distance = 0.0f;
};

/// A flat face of a wall: the plane through `origin` with the unit `normal` (into the particles)
/// and which element of the wall it is.
struct FlatFace {
    Vec3 origin, normal;
    std::int32_t element = 0;
};

/// The point of particle i farthest along -n (the deepest into a wall whose normal n points
/// into the particle): x - r n for a sphere, the support point of a superquadric. A candidate
/// search (margin > 0) judges every shape by its bounding sphere: a body may turn a corner
/// towards the wall before the next search without its centre moving.
inline Vec3 deepestPoint(const ParticleStore& p, std::size_t i, const Vec3& n,
                         double margin = 0.0) {
    if (p.isSphere(i) || margin > 0.0) return p.x[i] - p.radius[i] * n;
    const Superquadric& s = p.shapes[static_cast<std::size_t>(p.shape[i])].geometry;
    return p.x[i] + p.q[i] * superquadricSupportPoint(s, p.q[i].conjugate() * Vec3(-n));
}

class Wall {
  public:
    Wall(std::string name, int material, Motion motion)
        : name_(std::move(name)), material_(material), motion_(motion) {}
    virtual ~Wall() = default;

    const std::string& name() const { return name_; }
    int material() const { return material_; }
    const Motion& motion() const { return motion_; }
    virtual std::string kind() const = 0;

    /// Places the wall at time t (moving walls change their geometry).
    void setTime(double t) {
        time_ = t;
        moved(t);
    }
    double time() const { return time_; }

    /// True when the motion moves the shape itself, not only its surface (a drum turning about
    /// its own axis does not): such a wall's candidate contacts are found afresh every step.
    virtual bool shapeMoves() const { return false; }

    /// A bound on how fast any point of the surface moves now, for walls that move their shape
    /// but are not searched every step (meshes): the driver rebuilds the candidate lists once
    /// the surface can have moved half a skin since the last build. 0: nothing to track.
    virtual double surfaceSpeedBound() const { return 0.0; }

    /// Most touches one particle can have with one wall.
    static constexpr int kMaxTouches = 4;

    /// Writes the touches of particle i into out[0..n) and returns n (<= kMaxTouches): every
    /// element whose gap to the particle's surface is below `margin` (overlap > -margin), so
    /// margin 0 gives the contacts and margin = skin the candidates of a neighbour-list period.
    /// With margin > 0, non-spherical particles are judged by their bounding sphere: they may
    /// turn a corner towards the wall before the next search without their centre moving.
    /// A pure query, safe to call from several threads at once.
    virtual int touchesOf(const ParticleStore& p, std::size_t i, WallTouch* out,
                          double margin = 0.0) const = 0;

    /// Walls with many elements (triangle meshes) find a candidate's touches among a short list
    /// of elements kept with it, instead of searching the whole wall every step. At the
    /// candidate search: appends to `near` (ascending) the elements within `margin` of particle
    /// i (every body judged by its bounding sphere) with their distances, sets `seenAt` to where
    /// the particle's centre is in the wall's own frame, and returns 1 if i is a candidate (as
    /// touchesOf(p, i, ..., margin) > 0 would say), 0 if not; -1: the wall keeps no such list.
    virtual int candidateElements(const ParticleStore& /*p*/, std::size_t /*i*/, double /*margin*/,
                                  std::vector<NearElement>& /*near*/, Vec3& /*seenAt*/) const {
        return -1;
    }
    /// touchesOf(p, i, out) looking only at the elements [first, first + n) that
    /// candidateElements listed when the particle was at seenAt: the same touches, bit for bit,
    /// while the particle and the surface have moved apart by less than that margin since.
    virtual int touchesAmong(const ParticleStore& p, std::size_t i, const NearElement* /*first*/,
                             std::size_t /*n*/, const Vec3& /*seenAt*/, WallTouch* out) const {
        return touchesOf(p, i, out);
    }

    /// For walls made of flat faces alone (planes, boxes): writes the faces particle i can
    /// touch now into out[0..n) (n <= kMaxTouches), after the tests that need no support point,
    /// and returns n; its touches are then flatTouches (FlatTouchBatch.hpp) of those faces,
    /// which the driver finds for many particles at once. -1: the wall has other elements, its
    /// touches come from touchesOf alone. Margin as for touchesOf.
    virtual int flatFacesOf(const ParticleStore& /*p*/, std::size_t /*i*/, FlatFace* /*out*/,
                            double /*margin*/ = 0.0) const {
        return -1;
    }

    /// How the wall's surface moves now (Motion::Field): its velocity at any point, its angular
    /// velocity, and the centre torques on the wall are taken about.
    Motion::Field surfaceMotion() const { return motion_.fieldAt(time_); }
    /// Velocity of the wall surface at world point x (at the wall's time).
    Vec3 surfaceVelocity(const Vec3& x) const { return motion_.velocityAt(x, time_); }
    /// The wall's angular velocity now.
    Vec3 angularVelocity() const { return motion_.angularVelocityAt(time_); }

    /// True for walls whose elements are pieces of one continuous surface (triangle meshes): a
    /// contact that moves onto a neighbouring element keeps its history (matched by normal).
    virtual bool historyFollowsSurface() const { return false; }

  protected:
    /// The geometry's update for time t (after time() changed).
    virtual void moved(double /*t*/) {}

    std::string name_;
    int material_;
    Motion motion_;
    double time_ = 0.0;
};

} // namespace dem
