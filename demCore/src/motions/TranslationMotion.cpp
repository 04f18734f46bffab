#include "motions/TranslationMotion.hpp"

#include "io/Dict.hpp"
#include "motions/MotionTable.hpp"

#include <algorithm>

namespace dem {

Vec3 Translation::displacement(double t) const {
    t = std::max(t - start_, 0.0);
    return velocity_ * t;
}

Vec3 Translation::displacementRate(double t) const {
    if (t < start_) return Vec3::Zero();
    return velocity_;
}

Motion translationMotion(const Vec3& origin, const Vec3& velocity, double start) {
    Motion m;
    m.origin = origin;
    m.law = std::make_shared<Translation>(velocity, start);
    return m;
}

Motion readTranslationMotion(const MotionInput& in) {
    const Vec3 velocity = in.dict.getVec3("velocity");
    const double start = in.dict.getNonNegative("start", 0.0);
    return translationMotion(in.origin, velocity, start);
}

} // namespace dem
