#include "creation/Outlet.hpp"

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "sim/Simulation.hpp"

#include <cerrno>
#include <cstring>
#include <iomanip>
#include <sstream>

namespace dem {

Outlet::Outlet(std::string name, OutletSpec spec)
    : ParticleExchange(std::move(name)), spec_(std::move(spec)) {
    spec_.planeNormal.normalize();
}

bool Outlet::removes(const Vec3& x) const {
    if (spec_.region) return spec_.region->fits(x, 0.0);
    return (x - spec_.planePoint).dot(spec_.planeNormal) > 0.0;
}

void Outlet::start(const Simulation& sim, const std::filesystem::path& caseDir) {
    const auto dir = caseDir / "postProcessing" / name_ / timeName(sim.time());
    std::filesystem::create_directories(dir);
    file_ = dir / "removed.dat";
    out_.open(file_, std::ios::trunc);
    if (!out_) throw WriteError("cannot write " + file_.string() + ": " + std::strerror(errno));
    out_ << "# time id diameter mass n1 n2 a b c x y z vx vy vz\n" << std::setprecision(10);
}

bool Outlet::apply(Simulation& sim) {
    ParticleStore& p = sim.particles;
    bool removed = false;
    for (std::size_t k = p.nOwned(); k-- > 0;) {
        if (!removes(p.x[k])) continue;
        if (out_.is_open()) {
            // shape: exponents and half-axes (a sphere: 2, 2, r, r, r)
            double n1 = 2, n2 = 2;
            Vec3 ax = Vec3::Constant(p.radius[k]);
            if (!p.isSphere(k)) {
                const Superquadric& s = p.shapes[static_cast<std::size_t>(p.shape[k])].geometry;
                n1 = s.n1, n2 = s.n2, ax = s.halfAxes;
            }
            out_ << sim.time() << " " << p.id[k] << " " << 2.0 * p.equivalentRadius(k) << " "
                 << p.mass[k] << " " << n1 << " " << n2 << " " << ax.x() << " " << ax.y() << " "
                 << ax.z() << " " << p.x[k].x() << " " << p.x[k].y() << " " << p.x[k].z() << " "
                 << p.v[k].x() << " " << p.v[k].y() << " " << p.v[k].z() << "\n";
        }
        sim.tally().removed += sim.mechanicalEnergy(k);
        exchanged_.push_back(ExchangedParticle::of(p, k));
        mass_ += p.mass[k];
        count_ += 1.0;
        p.removeSwap(k);
        removed = true;
    }
    if (removed && out_.is_open() && !out_.flush())
        throw WriteError("outlet '" + name_ + "': cannot write " + file_.string() + ": " +
                         (errno ? std::strerror(errno) : "the write failed") +
                         " (a full disk or a file-size limit)");
    return removed;
}

void Outlet::save(std::map<std::string, double>& extras) const {
    extras["outlet:" + name_ + ":mass"] = mass_;
    extras["outlet:" + name_ + ":count"] = count_;
}

void Outlet::load(const std::map<std::string, double>& extras) {
    const auto m = extras.find("outlet:" + name_ + ":mass");
    const auto c = extras.find("outlet:" + name_ + ":count");
    mass_ = m == extras.end() ? 0.0 : m->second;
    count_ = c == extras.end() ? 0.0 : c->second;
}

std::string Outlet::summary(const Simulation&) const {
    std::ostringstream s;
    s.precision(6);
    s << "outlet '" << name_ << "': removed " << count_ << " particles, " << mass_ << " kg";
    return s.str();
}

} // namespace dem
