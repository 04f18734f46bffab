#include "walls/FlatTouchBatch.hpp"

namespace dem {

namespace {

/// The touch of particle i with face f given its deepest point (the support point along
/// -f.normal, world frame); false where the gap is not below margin.
bool touchAt(const ParticleStore& p, std::size_t i, const FlatFace& f, const Vec3& deep,
             double margin, WallTouch& out) {
    const double overlap = -(deep - f.origin).dot(f.normal);
    if (!(overlap > -margin)) return false;
    out = {static_cast<std::uint32_t>(i),  f.element, f.normal, overlap, p.equivalentRadius(i),
           deep + 0.5 * overlap * f.normal};
    return true;
}

} // namespace

void FlatTouchBatch::add(const ParticleStore& p, std::size_t i, const FlatFace* faces, int nf,
                         std::uint32_t tag) {
    const Superquadric* s = p.isSphere(i) ? nullptr : &p.shapes[std::size_t(p.shape[i])].geometry;
    const bool lanes = s && laneable(*s);
    const Mat3 R = lanes ? Mat3(p.q[i].toRotationMatrix()) : Mat3::Identity();
    for (int k = 0; k < nf; ++k) {
        face_[nFaces_] = faces[k];
        lane_[nFaces_] = lanes ? static_cast<std::int32_t>(nLanes_) : -1;
        if (lanes) lanes_.set(nLanes_++, *s, R, Vec3(-faces[k].normal));
        ++nFaces_;
    }
    particle_[nItems_] = static_cast<std::uint32_t>(i);
    tag_[nItems_] = tag;
    first_[++nItems_] = nFaces_;
}

void FlatTouchBatch::evaluate(const ParticleStore& p) {
    if (nLanes_ > 0) evaluateSupportPoints(lanes_, nLanes_);
    for (std::size_t q = 0; q < nItems_; ++q) {
        const std::size_t i = particle_[q];
        int n = 0;
        for (std::size_t f = first_[q]; f < first_[q + 1]; ++f) {
            const FlatFace& face = face_[f];
            // the deepest point: a sphere's in closed form, a two-exponent shape's from the
            // scalar support function
            const Vec3 deep = lane_[f] >= 0 ? Vec3(p.x[i] + lanes_.point(std::size_t(lane_[f])))
                                            : deepestPoint(p, i, face.normal);
            if (touchAt(p, i, face, deep, 0.0, touch_[first_[q] + std::size_t(n)])) ++n;
        }
        count_[q] = n;
    }
}

int flatTouches(const ParticleStore& p, std::size_t i, const FlatFace* faces, int nf,
                WallTouch* out, double margin) {
    if (nf <= 0) return 0;
    if (margin > 0.0) {
        // the candidate search: every body as its bounding sphere
        int n = 0;
        for (int k = 0; k < nf; ++k)
            if (touchAt(p, i, faces[k], deepestPoint(p, i, faces[k].normal, margin), margin,
                        out[n]))
                ++n;
        return n;
    }
    FlatTouchBatch b;
    b.add(p, i, faces, nf, 0);
    b.evaluate(p);
    for (int k = 0; k < b.count(0); ++k)
        out[k] = b.touches(0)[k];
    return b.count(0);
}

} // namespace dem
