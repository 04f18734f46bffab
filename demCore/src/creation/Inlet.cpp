#include "creation/Inlet.hpp"

#include "core/Error.hpp"
#include "sim/Simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dem {

Inlet::Inlet(std::string name, InletSpec spec)
    : ParticleExchange(std::move(name)), spec_(std::move(spec)) {}

double Inlet::due(double t) const {
    const double span = std::min(t, spec_.end) - spec_.start;
    if (!(span > 0.0)) return 0.0;
    return span * (spec_.massRate > 0.0 ? spec_.massRate : spec_.numberRate);
}

bool Inlet::apply(Simulation& sim) {
    const bool byMass = spec_.massRate > 0.0;
    const double target = due(sim.time());
    if ((byMass ? mass_ : count_) >= target) return false;
    ParticleStore& p = sim.particles;
    std::mt19937_64& rng = sim.rng();

    // what a new particle could touch: those near the region (bounding spheres)
    double rMax = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
        rMax = std::max(rMax, p.radius[i]);
    struct Near {
        Vec3 x;
        double r;
    };
    std::vector<Near> near;
    // a new superquadric's bounding radius is below |half-axes|, at most ~ d for aspect <= 3
    const double reach = rMax + 1.5 * spec_.sizes.maxDiameter();
    const Vec3 lo = spec_.region.lo() - Vec3::Constant(reach);
    const Vec3 hi = spec_.region.hi() + Vec3::Constant(reach);
    for (std::size_t i = 0; i < p.size(); ++i)
        if ((p.x[i] - lo).minCoeff() >= 0.0 && (hi - p.x[i]).minCoeff() >= 0.0)
            near.push_back({p.x[i], p.radius[i]});

    bool added = false;
    while ((byMass ? mass_ : count_) < target) {
        const double d = spec_.sizes.sample(rng);
        Superquadric shape;
        double bound = 0.5 * d;
        const bool sphere = spec_.shapes.spheres();
        if (!sphere) {
            shape = spec_.shapes.sample(d, rng);
            bound = shape.halfAxes.norm();
        }
        bool placed = false;
        Vec3 x;
        for (int a = 0; a < spec_.attempts && !placed; ++a) {
            const std::optional<Vec3> at = spec_.region.randomPoint(bound, rng);
            if (!at)
                throw CaseError("inlet '" + name() + "': its region holds no particle of size " +
                                std::to_string(2 * bound) + " m whole (10,000 random points " +
                                "tried): it is smaller or thinner than the particles");
            x = *at;
            placed = std::none_of(near.begin(), near.end(), [&](const Near& n) {
                return (n.x - x).squaredNorm() < (n.r + bound) * (n.r + bound);
            });
        }
        if (!placed) { // full for now: the rest waits for the next step
            ++blockedSteps_;
            break;
        }
        const std::size_t i =
            sphere
                ? p.addSphere(p.nextId(), spec_.material, 0.5 * d, spec_.density, x, spec_.velocity)
                : p.addSuperquadric(p.nextId(), spec_.material, shape, spec_.density, x,
                                    spec_.shapes.orientation(rng), spec_.velocity);
        near.push_back({x, p.radius[i]});
        exchanged_.push_back(ExchangedParticle::of(p, i));
        mass_ += p.mass[i];
        count_ += 1.0;
        sim.tally().inserted += sim.mechanicalEnergy(i);
        added = true;
    }
    return added;
}

void Inlet::save(std::map<std::string, double>& extras) const {
    extras["inlet:" + name_ + ":mass"] = mass_;
    extras["inlet:" + name_ + ":count"] = count_;
    extras["inlet:" + name_ + ":blocked"] = blockedSteps_;
}

void Inlet::load(const std::map<std::string, double>& extras) {
    auto get = [&](const std::string& k) {
        const auto it = extras.find("inlet:" + name_ + ":" + k);
        return it == extras.end() ? 0.0 : it->second;
    };
    mass_ = get("mass"), count_ = get("count"), blockedSteps_ = get("blocked");
}

std::string Inlet::summary(const Simulation& sim) const {
    std::ostringstream s;
    s.precision(6);
    const double due = this->due(sim.time());
    s << "inlet '" << name_ << "': " << count_ << " particles, " << mass_ << " kg";
    if (spec_.massRate > 0.0)
        s << " of " << due << " kg due (" << (due > 0 ? 100.0 * mass_ / due : 100.0) << " %)";
    else
        s << " (" << due << " particles due)";
    if (blockedSteps_ > 0) s << "; no room in " << blockedSteps_ << " steps";
    return s.str();
}

} // namespace dem
