#include "contact/HertzMindlin.hpp"

#include "contact/Restitution.hpp"
#include "contact/TangentialSpring.hpp"
#include "core/Error.hpp"
#include "io/Dict.hpp"
#include "sim/PairSweep.hpp"

#include <cmath>

namespace dem {

HertzMindlin::HertzMindlin(const HertzMindlinParams& p) : p_(p) {
    init();
}

HertzMindlin::HertzMindlin(const ContactLawInput& in) {
    const Dict& d = in.dict;
    p_.common = readCommonContactParams(d);
    for (const Material* m : {&in.a, &in.b}) {
        if (!(m->youngsModulus > 0.0))
            d.failHere("model hertzMindlin needs 'youngsModulus' > 0 for material '" + m->name +
                       "'");
        if (!(m->poissonRatio > -1.0 && m->poissonRatio < 0.5))
            d.failHere("material '" + m->name + "': poissonRatio must be in (-1, 0.5)");
    }
    p_.effYoungs = effectiveYoungs(in.a, in.b);
    p_.effShear = effectiveShear(in.a, in.b);
    p_.tangentialDampingRatio = d.getNonNegative("tangentialDampingRatio", 1.0);
    init();
}

void HertzMindlin::init() {
    if (!(p_.effYoungs > 0.0 && p_.effShear > 0.0))
        throw CaseError("hertzMindlin: effective moduli must be positive");
    alpha_ = hertzDampingAlpha(p_.common.restitution);
}

DEM_ALWAYS_INLINE ContactForce HertzMindlin::compute(const ContactGeometry& g, ContactHistory& h,
                                                     double dt) const {
    ContactForce f;
    const double d = g.overlap;
    const double sqrtRd = std::sqrt(g.effRadius * d);
    const double kh = 4.0 / 3.0 * p_.effYoungs * std::sqrt(g.effRadius);
    const double spring = 4.0 / 3.0 * p_.effYoungs * sqrtRd * d; // kh d^1.5
    const double vn = g.vRel.dot(g.normal);
    const double cn = alpha_ * std::sqrt(g.effMass * kh) * std::sqrt(std::sqrt(d));
    normalSpringDashpot(spring, -cn * vn, 0.4 * spring * d, g, f); // energy (2/5) kh d^2.5
    const double fn = f.normalForce;

    // Mindlin no-slip stiffness; the dashpot uses the same dimensionless damping as the normal
    // direction, on the tangential stiffness (EDEM's convention), times the user's ratio.
    const double kt = 8.0 * p_.effShear * sqrtRd;
    const double sn = 2.0 * p_.effYoungs * sqrtRd; // dFn/d(delta)
    const double ct = p_.tangentialDampingRatio * (sn > 0.0 ? cn * std::sqrt(kt / sn) : 0.0);
    tangentialSpringStep(g, kt, ct, p_.common.friction * fn, dt, h, f);
    applyRollingResistance(p_.common, g, f);
    return f;
}

ContactForce HertzMindlin::evaluate(const ContactGeometry& g, ContactHistory& h, double dt) const {
    return compute(g, h, dt);
}

PairKernel HertzMindlin::pairKernel() const {
    return &sweepPairs<HertzMindlin>;
}

double HertzMindlin::collisionTime(double effMass, double effRadius, double impactSpeed) const {
    const double kh = 4.0 / 3.0 * p_.effYoungs * std::sqrt(effRadius);
    const double T = std::pow(effMass * effMass / (kh * kh * impactSpeed), 0.2);
    return dimensionlessHertzCollision(alpha_).duration * T;
}

double HertzMindlin::maxOverlap(double effMass, double effRadius, double impactSpeed) const {
    const double kh = 4.0 / 3.0 * p_.effYoungs * std::sqrt(effRadius);
    const double T = std::pow(effMass * effMass / (kh * kh * impactSpeed), 0.2);
    return dimensionlessHertzCollision(alpha_).maxOverlap * impactSpeed * T;
}

std::vector<std::pair<std::string, double>> HertzMindlin::coefficients() const {
    return {{"effectiveYoungsModulus", p_.effYoungs},
            {"effectiveShearModulus", p_.effShear},
            {"restitution", p_.common.restitution},
            {"dampingAlpha", alpha_},
            {"tangentialDampingRatio", p_.tangentialDampingRatio},
            {"friction", p_.common.friction},
            {"rollingFriction", p_.common.rollingFriction}};
}

} // namespace dem
