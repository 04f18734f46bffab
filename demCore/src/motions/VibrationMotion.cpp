#include "motions/VibrationMotion.hpp"

#include "io/DictKeys.hpp"
#include "motions/MotionTable.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

Vec3 Vibration::displacement(double t) const {
    t = std::max(t - start_, 0.0);
    Vec3 d = Vec3::Zero();
    if (frequency_ != 0.0)
        for (int k = 0; k < 3; ++k)
            d[k] += amplitude_[k] * std::sin(2.0 * kPi * frequency_ * t + phase_[k]);
    return d;
}

Vec3 Vibration::displacementRate(double t) const {
    if (t < start_) return Vec3::Zero();
    t -= start_;
    Vec3 v = Vec3::Zero();
    if (frequency_ != 0.0) {
        const double w = 2.0 * kPi * frequency_;
        for (int k = 0; k < 3; ++k)
            v[k] += amplitude_[k] * w * std::cos(w * t + phase_[k]);
    }
    return v;
}

Motion vibrationMotion(const Vec3& origin, const Vec3& amplitude, const Vec3& phase,
                       double frequency, double start) {
    Motion m;
    m.origin = origin;
    m.law = std::make_shared<Vibration>(amplitude, phase, frequency, start);
    return m;
}

Motion readVibrationMotion(const MotionInput& in) {
    const Dict& d = in.dict;
    const double frequency = d.getPositive("frequency");
    // amplitude: three numbers (per axis), or one along 'direction'
    Vec3 amplitude;
    if (d.has("direction")) {
        const Vec3 dir = getDirection(d, "direction");
        if (d.isList("amplitude"))
            d.fail("amplitude", "one number (the amplitude along 'direction')");
        amplitude = d.getPositive("amplitude") * dir.normalized();
    } else {
        if (!d.isList("amplitude"))
            d.fail("amplitude", "[ax, ay, az] in m (or one number with a 'direction')");
        amplitude = d.getVec3("amplitude");
    }
    const Vec3 phase = getScalarOrVec3(d, "phase", Vec3::Zero()) * (kPi / 180.0);
    // a vibrating wall turns about nothing; torques are taken about its moving origin
    const Vec3 origin = d.getVec3("origin", in.origin);
    const double start = d.getNonNegative("start", 0.0);
    return vibrationMotion(origin, amplitude, phase, frequency, start);
}

} // namespace dem
