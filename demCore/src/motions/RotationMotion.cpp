#include "motions/RotationMotion.hpp"

#include "io/DictKeys.hpp"
#include "motions/MotionTable.hpp"

#include <cmath>

namespace dem {

Motion rotationMotion(const Vec3& origin, const Vec3& axis, double omega) {
    Motion m;
    m.origin = origin;
    m.axis = axis.normalized();
    m.law = std::make_shared<SteadyRotation>(omega);
    return m;
}

Motion readRotationMotion(const MotionInput& in) {
    const Dict& d = in.dict;
    if (in.ownAxisOnly && (d.has("origin") || d.has("axis")))
        d.fail(d.has("origin") ? "origin" : "axis",
               "no 'origin' or 'axis' for a cylinder wall: it rotates about its own axis");
    Motion m;
    m.origin = d.getVec3("origin", in.origin);
    m.axis = getDirection(d, "axis", in.axis).normalized();
    d.requireOneOf({"rpm", "criticalSpeedFraction"},
                   "give exactly one of 'rpm' or 'criticalSpeedFraction'");
    double omega = 0.0;
    if (d.has("rpm")) {
        omega = d.getDouble("rpm") * 2.0 * kPi / 60.0;
    } else {
        if (!(in.drumRadius > 0))
            d.fail("criticalSpeedFraction",
                   "a cylinder or mill wall (only a drum has a critical speed)");
        // centrifuging speed of a particle of mean size touching the shell
        const double g = in.gravity.norm();
        const double wc = std::sqrt(g / (in.drumRadius - in.meanRadius));
        omega = d.getPositive("criticalSpeedFraction") * wc;
    }
    m.law = std::make_shared<SteadyRotation>(omega);
    return m;
}

} // namespace dem
