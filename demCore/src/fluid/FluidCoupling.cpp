#include "fluid/FluidCoupling.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

double particleVolume(const ParticleStore& p, std::size_t i) {
    if (p.isSphere(i)) return 4.0 / 3.0 * kPi * (p.radius[i] * p.radius[i] * p.radius[i]);
    return p.shapes[static_cast<std::size_t>(p.shape[i])].properties.volume;
}

SampleLattice sampleLattice(const Vec3& half, const Superquadric* s, int perAxis) {
    SampleLattice lattice;
    // cell-centred lattice: perAxis cells across the longest axis, as many of the same size
    // across the others as fit
    const double h = 2.0 * half.maxCoeff() / std::max(perAxis, 1);
    lattice.pitch = h;
    int n[3];
    for (int k = 0; k < 3; ++k)
        n[k] = std::max(1, static_cast<int>(std::lround(2.0 * half[k] / h)));
    for (int a = 0; a < n[0]; ++a)
        for (int b = 0; b < n[1]; ++b)
            for (int c = 0; c < n[2]; ++c) {
                const Vec3 body((a + 0.5) / n[0] * 2.0 * half[0] - half[0],
                                (b + 0.5) / n[1] * 2.0 * half[1] - half[1],
                                (c + 0.5) / n[2] * 2.0 * half[2] - half[2]);
                const bool inside =
                    s ? s->insideFunction(body) <= 1.0 : body.squaredNorm() <= half[0] * half[0];
                if (inside) lattice.offsets.push_back(body);
            }
    if (lattice.offsets.empty()) lattice.offsets.push_back(Vec3::Zero());
    for (const Vec3& o : lattice.offsets)
        lattice.spread = std::max(lattice.spread, o.norm());
    return lattice;
}

std::size_t volumeSamplePoints(const ParticleStore& p, std::size_t i, int perAxis,
                               std::vector<Vec3>& out) {
    const Superquadric* s =
        p.isSphere(i) ? nullptr : &p.shapes[static_cast<std::size_t>(p.shape[i])].geometry;
    const Vec3 half = s ? s->halfAxes : Vec3::Constant(p.radius[i]);
    const SampleLattice lattice = sampleLattice(half, s, perAxis);
    const Mat3 R = p.q[i].toRotationMatrix();
    for (const Vec3& o : lattice.offsets)
        out.push_back(p.x[i] + R * o);
    return lattice.offsets.size();
}

void setFluidLoads(ParticleStore& p, const std::vector<Vec3>& force,
                   const std::vector<Vec3>& torque) {
    if (force.size() != p.nOwned() || torque.size() != p.nOwned())
        throw RunError("setFluidLoads: " + std::to_string(force.size()) + " forces and " +
                       std::to_string(torque.size()) + " torques for " +
                       std::to_string(p.nOwned()) + " particles");
    // the force array holds the loads of the step just ended, which the next step's first half
    // kick takes: swap the fluid's part there too, so the new load acts over exactly the
    // interval it was given for (the impulse is then F times the interval, as the fluid's)
    const std::size_t n = p.nOwned();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        p.force[i] += force[i] - p.fluidForce[i];
        p.torque[i] += torque[i] - p.fluidTorque[i];
        p.fluidForce[i] = force[i];
        p.fluidTorque[i] = torque[i];
    }
}

Vec3 totalFluidForce(const ParticleStore& p) {
    Vec3 f = Vec3::Zero();
    for (std::size_t i = 0; i < p.nOwned(); ++i)
        f += p.fluidForce[i];
    return f;
}

} // namespace dem
