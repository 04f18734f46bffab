#include "functions/CoarseGraining.hpp"

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/Dict.hpp"
#include "io/Hdf5File.hpp"
#include "io/XdmfIndex.hpp"
#include "sim/Simulation.hpp"

#include <cstdio>
#include <sstream>

namespace dem {

namespace fs = std::filesystem;

namespace {
// five-point Gauss-Legendre on [0, 1]
constexpr double kGaussS[5] = {0.046910077030668, 0.230765344947158, 0.5, 0.769234655052842,
                               0.953089922969332};
constexpr double kGaussW[5] = {0.118463442528095, 0.239314335249683, 0.284444444444444,
                               0.239314335249683, 0.118463442528095};
} // namespace

CoarseGrainingFunction::CoarseGrainingFunction(const std::string& name, const Dict& d)
    : FunctionObject(name, d), grid_(SamplingGrid::read(d.sub("grid"))) {
    const std::string k = d.getChoice("kernel", {"lucy", "gaussian"}, "lucy");
    kernel_ = CgKernel::make(k == "lucy" ? CgKernel::Type::lucy : CgKernel::Type::gaussian,
                             d.getPositive("width"));
    sampleInterval_ = d.getNonNegative("sampleInterval", 0.0);
    timeStart_ = d.getNonNegative("timeStart", 0.0);
    if (!(interval_ > 0.0)) d.fail("interval", "the time over which each record averages, > 0 s");
    d.rejectUnknown({"type", "interval", "timeStart", "grid", "kernel", "width", "sampleInterval"});
}

void CoarseGrainingFunction::start(const Simulation& sim, const fs::path& caseDir) {
    dir_ = outputDir(caseDir, sim.time());
    const auto n = static_cast<std::size_t>(grid_.cellCount());
    points_.resize(n);
    cellVolume_.resize(n);
    for (std::size_t c = 0; c < n; ++c) {
        points_[c] = grid_.cellCentre(static_cast<int>(c));
        cellVolume_[c] = grid_.cellVolume(static_cast<int>(c));
    }
    for (auto* v : {&mass_, &volume_, &number_, &d1_, &d2_, &d3_})
        v->assign(n, 0.0);
    momentum_.assign(3 * n, 0.0);
    mvv_.assign(9 * n, 0.0);
    contact_.assign(9 * n, 0.0);
    samples_ = 0;
    records_.clear();
    recordStart_ = sim.time();
    lastSample_ = -1e300;
    sampleNext_ = true;
}

void CoarseGrainingFunction::contacts(const Simulation& sim,
                                      const std::vector<ContactEvent>& events) {
    const double t = sim.time();
    auto due = [&](double at) {
        return at >= timeStart_ - 0.5 * sim.dt &&
               at >= lastSample_ + sampleInterval_ * (1.0 - 1e-9);
    };
    if (due(t)) {
        lastSample_ = t;
        ++samples_;
        sampleParticles(sim);
        const ParticleStore& p = sim.particles;
        for (const ContactEvent& e : events) {
            if (e.wall >= 0)
                addBranch(p.x[e.i], e.point, e.force);
            else
                addBranch(p.x[e.i], p.x[static_cast<std::size_t>(e.j)], e.force);
        }
    }
    sampleNext_ = due(t + sim.dt);
}

void CoarseGrainingFunction::sampleParticles(const Simulation& sim) {
    const ParticleStore& p = sim.particles;
    const double cut = kernel_.cutoff(), cut2 = cut * cut;
    for (std::size_t i = 0; i < p.nOwned(); ++i) {
        const Vec3& x = p.x[i];
        if (grid_.cellOf(x) < 0) continue; // only the grains in the grid count
        near_.clear();
        weight_.clear();
        double sum = 0.0;
        grid_.forCellsNear(x, cut, [&](int c) {
            const double r2 = (points_[static_cast<std::size_t>(c)] - x).squaredNorm();
            if (r2 >= cut2) return;
            const double w = kernel_(r2);
            if (!(w > 0.0)) return;
            near_.push_back(c);
            weight_.push_back(w);
            sum += w * cellVolume_[static_cast<std::size_t>(c)];
        });
        if (!(sum > 0.0)) { // the kernel is narrower than the grid: all to its own cell
            near_.assign(1, grid_.cellOf(x));
            weight_.assign(1, 1.0);
            sum = cellVolume_[static_cast<std::size_t>(near_[0])];
        }
        const double d = 2.0 * p.equivalentRadius(i);
        const double m = p.mass[i], vol = kPi / 6.0 * d * d * d;
        const Vec3& v = p.v[i];
        for (std::size_t k = 0; k < near_.size(); ++k) {
            const auto c = static_cast<std::size_t>(near_[k]);
            const double w = weight_[k] / sum;
            mass_[c] += w * m;
            volume_[c] += w * vol;
            number_[c] += w;
            d1_[c] += w * d;
            d2_[c] += w * d * d;
            d3_[c] += w * d * d * d;
            for (int a = 0; a < 3; ++a) {
                momentum_[3 * c + a] += w * m * v[a];
                for (int b = 0; b < 3; ++b)
                    mvv_[9 * c + 3 * a + b] += w * m * v[a] * v[b];
            }
        }
    }
}

void CoarseGrainingFunction::addBranch(const Vec3& from, const Vec3& to, const Vec3& force) {
    // sum f (from - to) psi: psi the kernel integrated along the branch from `from` to `to`
    const Vec3 branch = from - to;
    const Vec3 mid = 0.5 * (from + to);
    const double cut = kernel_.cutoff();
    const double reach = cut + 0.5 * branch.norm();
    const Mat3 fb = force * branch.transpose();
    grid_.forCellsNear(mid, reach, [&](int c) {
        const Vec3& r = points_[static_cast<std::size_t>(c)];
        if ((r - mid).squaredNorm() >= reach * reach) return;
        double psi = 0.0;
        for (int q = 0; q < 5; ++q)
            psi += kGaussW[q] * kernel_((r - from + kGaussS[q] * branch).squaredNorm());
        if (psi == 0.0) return;
        double* s = &contact_[9 * static_cast<std::size_t>(c)];
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
                s[3 * a + b] += psi * fb(a, b);
    });
}

void CoarseGrainingFunction::execute(const Simulation& sim) {
    if (samples_ == 0) return; // nothing sampled yet (the run's start): no empty record
    const auto n = points_.size();
    CgFields& f = last_;
    f = CgFields{};
    f.time = sim.time();
    f.averagedOver = sim.time() - recordStart_;
    f.samples = samples_;
    f.points = points_;
    f.volume = cellVolume_;
    const double inv = samples_ > 0 ? 1.0 / static_cast<double>(samples_) : 0.0;
    for (auto* v : {&f.density, &f.solidFraction, &f.numberDensity, &f.meanDiameter,
                    &f.sauterDiameter, &f.temperature})
        v->assign(n, 0.0);
    f.velocity.assign(3 * n, 0.0);
    for (auto* v : {&f.kineticStress, &f.contactStress, &f.stress})
        v->assign(9 * n, 0.0);
    // the sums are already per volume: each particle's weights are phi / sum(phi dV)
    for (std::size_t c = 0; c < n; ++c) {
        const double rho = mass_[c] * inv;
        f.density[c] = rho;
        f.solidFraction[c] = volume_[c] * inv;
        f.numberDensity[c] = number_[c] * inv;
        f.meanDiameter[c] = number_[c] > 0.0 ? d1_[c] / number_[c] : 0.0;
        f.sauterDiameter[c] = d2_[c] > 0.0 ? d3_[c] / d2_[c] : 0.0;
        for (int a = 0; a < 3; ++a)
            f.velocity[3 * c + a] = mass_[c] > 0.0 ? momentum_[3 * c + a] / mass_[c] : 0.0;
        double trace = 0.0;
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) {
                const std::size_t ab = 9 * c + 3 * static_cast<std::size_t>(a) + b;
                const double pa = momentum_[3 * c + a] * inv;
                const double pb = momentum_[3 * c + b] * inv;
                const double sk = mvv_[ab] * inv - (rho > 0.0 ? pa * pb / rho : 0.0);
                f.kineticStress[ab] = sk;
                f.contactStress[ab] = contact_[ab] * inv;
                f.stress[ab] = sk + f.contactStress[ab];
                if (a == b) trace += sk;
            }
        f.temperature[c] = rho > 0.0 ? trace / (3.0 * rho) : 0.0;
    }
    writeRecord();
    for (auto* v : {&mass_, &volume_, &number_, &d1_, &d2_, &d3_, &momentum_, &mvv_, &contact_})
        std::fill(v->begin(), v->end(), 0.0);
    samples_ = 0;
    recordStart_ = sim.time();
}

void CoarseGrainingFunction::writeRecord() {
    char stepName[32];
    std::snprintf(stepName, sizeof stepName, "_%06zu.h5", records_.size());
    const std::string file = name_ + stepName;
    const CgFields& f = last_;
    const std::size_t n = f.points.size();
    Hdf5Output h5(dir_ / file);
    h5.write("points", f.points);
    h5.write("density", f.density.data(), n);
    h5.write("solidFraction", f.solidFraction.data(), n);
    h5.write("numberDensity", f.numberDensity.data(), n);
    h5.write("meanDiameter", f.meanDiameter.data(), n);
    h5.write("sauterDiameter", f.sauterDiameter.data(), n);
    h5.write("granularTemperature", f.temperature.data(), n);
    h5.write("velocity", f.velocity.data(), n, 3);
    h5.write("kineticStress", f.kineticStress.data(), n, 9);
    h5.write("contactStress", f.contactStress.data(), n, 9);
    h5.write("stress", f.stress.data(), n, 9);
    h5.write("cellVolume", f.volume.data(), n);
    h5.attribute("time", f.time);
    h5.attribute("averagedOver", f.averagedOver);
    h5.attribute("samples", static_cast<unsigned long long>(f.samples));
    h5.commit();
    records_.push_back({file, f.time});
    writeIndex();
}

void CoarseGrainingFunction::writeIndex() const {
    const std::string dims = xdmfDimensions(grid_.divisions());
    const std::pair<const char*, int> fields[] = {
        {"density", 1},      {"solidFraction", 1},  {"numberDensity", 1},
        {"meanDiameter", 1}, {"sauterDiameter", 1}, {"granularTemperature", 1},
        {"velocity", 3},     {"kineticStress", 9},  {"contactStress", 9},
        {"stress", 9},       {"cellVolume", 1}};
    std::vector<XdmfGrid> grids;
    for (const auto& [file, time] : records_) {
        std::string g = xdmfStructuredGrid(file, dims);
        for (const auto& [field, comps] : fields)
            g += xdmfAttribute(file, field, {field, dims, comps}, "Node");
        grids.push_back({file, time, g});
    }
    writeXdmfIndex(dir_ / (name_ + ".xdmf"), name_, grids);
}

std::unique_ptr<FunctionObject> makeCoarseGrainingFunction(const std::string& name, const Dict& d) {
    return std::make_unique<CoarseGrainingFunction>(name, d);
}

} // namespace dem
