#include "walls/FlatTouchBatch.hpp"

namespace dem {

void FlatTouchBatch::add(const ParticleStore& p, std::size_t i, const FlatFace* faces, int nf,
                         std::uint32_t tag) {
    const bool lanes = flatTouchesInLanes(p, i);
    const Mat3 R = lanes ? Mat3(p.q[i].toRotationMatrix()) : Mat3::Identity();
    for (int k = 0; k < nf; ++k) {
        face_[nFaces_] = faces[k];
        lane_[nFaces_] = lanes ? static_cast<std::int32_t>(nLanes_) : -1;
        if (lanes)
            lanes_.set(nLanes_++, p.shapes[std::size_t(p.shape[i])].geometry, R,
                       Vec3(-faces[k].normal));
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
            if (flatTouchAt(p, i, face, deep, 0.0, touch_[first_[q] + std::size_t(n)])) ++n;
        }
        count_[q] = n;
    }
}

int flatTouchesAlone(const ParticleStore& p, std::size_t i, const FlatFace* faces, int nf,
                     WallTouch* out) {
    FlatTouchBatch b;
    b.add(p, i, faces, nf, 0);
    b.evaluate(p);
    for (int k = 0; k < b.count(0); ++k)
        out[k] = b.touches(0)[k];
    return b.count(0);
}

} // namespace dem
