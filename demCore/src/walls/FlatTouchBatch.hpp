// The touches of many particles with flat faces (planes, box faces, end caps), found together.
//
// A particle touches a flat face where its support point along -n (the face's normal n points
// into it) lies behind the face. For a sphere that point is x - r n; a superquadric's needs
// three powers (shapes/SupportFunction.hpp), which for a bed on a floor or against the sides of
// a box is most of the walls' cost. Here the faces of several particles are queued and their
// support points evaluated together in vector lanes (contact/SupportLanes.hpp), in the same
// arithmetic whether a face comes alone or in a full batch: a touch does not depend on which
// others shared its batch, nor on the instruction set. Two-exponent shapes (not laneable) take
// the scalar support point.
#pragma once

#include "contact/SupportLanes.hpp"
#include "walls/Wall.hpp"

#include <cstdint>

namespace dem {

class FlatTouchBatch {
  public:
    /// most faces a batch holds
    static constexpr std::size_t kFaces = SupportPointLanes::kLanes;

    /// Whether nf more faces fit.
    bool fits(int nf) const { return nFaces_ + static_cast<std::size_t>(nf) <= kFaces; }
    std::size_t items() const { return nItems_; }

    /// Queues the faces [faces, faces + nf) of particle i (0 < nf <= Wall::kMaxTouches, and
    /// fits(nf)) as one item; tag is the caller's name for it. (Any particle may be queued;
    /// only those of flatTouchesInLanes gain by it.)
    void add(const ParticleStore& p, std::size_t i, const FlatFace* faces, int nf,
             std::uint32_t tag);

    /// Finds the touches of every item queued.
    void evaluate(const ParticleStore& p);

    /// Item q's tag, and its touches (after evaluate): the faces its particle reaches, in the
    /// order they were given.
    std::uint32_t tag(std::size_t q) const { return tag_[q]; }
    const WallTouch* touches(std::size_t q) const { return touch_ + first_[q]; }
    int count(std::size_t q) const { return count_[q]; }

    /// Empties the batch.
    void clear() { nItems_ = nFaces_ = nLanes_ = 0; }

  private:
    SupportPointLanes lanes_;
    FlatFace face_[kFaces];
    std::int32_t lane_[kFaces]; ///< the face's lane, or -1: without lanes
    std::uint32_t particle_[kFaces], tag_[kFaces];
    std::size_t first_[kFaces + 1] = {0}; ///< item q's faces and touches: [first_[q], first_[q+1])
    int count_[kFaces];
    WallTouch touch_[kFaces];
    std::size_t nItems_ = 0, nFaces_ = 0, nLanes_ = 0;
};

/// Whether particle i's support points come from the lanes (a one-exponent superquadric); a
/// sphere's are in closed form and a two-exponent shape's from the scalar support function, so
/// their touches need no batch.
inline bool flatTouchesInLanes(const ParticleStore& p, std::size_t i) {
    return !p.isSphere(i) && laneable(p.shapes[static_cast<std::size_t>(p.shape[i])].geometry);
}

/// The touch of particle i with face f given its deepest point (the support point along
/// -f.normal, world frame); false where the gap is not below margin.
inline bool flatTouchAt(const ParticleStore& p, std::size_t i, const FlatFace& f, const Vec3& deep,
                        double margin, WallTouch& out) {
    const double overlap = -(deep - f.origin).dot(f.normal);
    if (!(overlap > -margin)) return false;
    out = {static_cast<std::uint32_t>(i),  f.element, f.normal, overlap, p.equivalentRadius(i),
           deep + 0.5 * overlap * f.normal};
    return true;
}

/// flatTouches of a particle of flatTouchesInLanes: a batch of one.
int flatTouchesAlone(const ParticleStore& p, std::size_t i, const FlatFace* faces, int nf,
                     WallTouch* out);

/// The touches of particle i with the faces [faces, faces + nf) (at most Wall::kMaxTouches), as
/// FlatTouchBatch finds them; with margin > 0 every body is judged by its bounding sphere (the
/// candidate search, Wall::touchesOf). Returns how many were written into out.
inline int flatTouches(const ParticleStore& p, std::size_t i, const FlatFace* faces, int nf,
                       WallTouch* out, double margin = 0.0) {
    if (nf <= 0) return 0;
    if (margin == 0.0 && flatTouchesInLanes(p, i)) return flatTouchesAlone(p, i, faces, nf, out);
    // the candidate search (every body as its bounding sphere), spheres and two-exponent
    // shapes: the deepest points one at a time, as a batch has them
    int n = 0;
    for (int k = 0; k < nf; ++k)
        if (flatTouchAt(p, i, faces[k], deepestPoint(p, i, faces[k].normal, margin), margin,
                        out[n]))
            ++n;
    return n;
}

} // namespace dem
