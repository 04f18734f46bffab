#include "functions/HeapAngle.hpp"

#include "io/Dict.hpp"
#include "particles/ParticleStore.hpp"
#include "shapes/SupportFunction.hpp"
#include "sim/Simulation.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

namespace {

/// Least-squares slope of y against x; 0 with fewer than two points.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
    const std::size_t n = x.size();
    if (n < 2) return 0.0;
    double mx = 0, my = 0;
    for (std::size_t k = 0; k < n; ++k)
        mx += x[k], my += y[k];
    mx /= double(n), my /= double(n);
    double sxy = 0, sxx = 0;
    for (std::size_t k = 0; k < n; ++k)
        sxy += (x[k] - mx) * (y[k] - my), sxx += (x[k] - mx) * (x[k] - mx);
    return sxx > 0 ? sxy / sxx : 0.0;
}

} // namespace

HeapProfile measureHeap(const std::vector<HeapGrain>& grains, const HeapSettings& s, double depth) {
    HeapProfile h;
    if (grains.empty() || !(s.binWidth > 0)) return h;
    double lo = grains[0].along, hi = lo, floor = grains[0].bottom;
    for (const HeapGrain& g : grains) {
        lo = std::min(lo, g.along), hi = std::max(hi, g.along);
        floor = std::min(floor, g.bottom);
    }
    lo -= 0.5 * s.binWidth; // the first grain mid-bin: lattice-like rows do not sit on bin edges
    const std::size_t nb = static_cast<std::size_t>((hi - lo) / s.binWidth) + 1;
    std::vector<double> top(nb, floor);
    auto binOf = [&](double a) {
        return std::min(nb - 1, static_cast<std::size_t>((a - lo) / s.binWidth));
    };
    double meanDiameter = 0;
    for (const HeapGrain& g : grains) {
        const std::size_t b = binOf(g.along);
        top[b] = std::max(top[b], g.top);
        meanDiameter += std::cbrt(6.0 * g.volume / kPi);
    }
    meanDiameter /= double(grains.size());
    const std::size_t peak =
        static_cast<std::size_t>(std::max_element(top.begin(), top.end()) - top.begin());
    h.height = top[peak] - floor;
    if (!(h.height > 0)) return h;

    // a flank: from the peak outward while bins stay above the low fraction, fitting those
    // between the two fractions
    auto flank = [&](int dir, int* used) {
        std::vector<double> x, y;
        for (long b = long(peak); b >= 0 && b < long(nb); b += dir) {
            const double z = top[std::size_t(b)] - floor;
            if (z < s.fitLow * h.height) break;
            if (z <= s.fitHigh * h.height) {
                x.push_back(lo + (double(b) + 0.5) * s.binWidth);
                y.push_back(z);
            }
        }
        *used = int(x.size());
        return std::atan(std::abs(slope(x, y))) * 180.0 / kPi;
    };
    h.angleLeft = flank(-1, &h.binsLeft);
    h.angleRight = flank(+1, &h.binsRight);
    const int fitted = (h.binsLeft >= 2) + (h.binsRight >= 2);
    if (fitted > 0)
        h.angle =
            ((h.binsLeft >= 2 ? h.angleLeft : 0.0) + (h.binsRight >= 2 ? h.angleRight : 0.0)) /
            fitted;

    // packing inside the upper half: bins above half height, a grain diameter in from the
    // floor and from the bin's top
    auto inside = [&](std::size_t b) { return top[b] - floor >= 0.5 * h.height; };
    double vSolid = 0, vBulk = 0;
    for (const HeapGrain& g : grains) {
        const std::size_t b = binOf(g.along);
        if (inside(b) && g.centre >= floor + meanDiameter && g.centre <= top[b] - meanDiameter)
            vSolid += g.volume;
    }
    for (std::size_t b = 0; b < nb; ++b)
        if (inside(b))
            vBulk += std::max(0.0, top[b] - floor - 2 * meanDiameter) * s.binWidth * depth;
    h.packing = vBulk > 0 ? vSolid / vBulk : 0.0;
    return h;
}

std::vector<HeapGrain> heapGrains(const ParticleStore& p, int axis, double* depth) {
    std::vector<HeapGrain> g(p.size());
    const int across = 1 - axis;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (std::size_t i = 0; i < p.size(); ++i) {
        double up = p.radius[i], down = p.radius[i], side = p.radius[i];
        double volume = 4.0 / 3.0 * kPi * std::pow(p.radius[i], 3);
        if (!p.isSphere(i)) {
            // the true extent of the shape up, down and sideways, from its support function
            const ShapeEntry& e = p.shapes[static_cast<std::size_t>(p.shape[i])];
            const Mat3 Rt = p.q[i].toRotationMatrix().transpose();
            up = superquadricSupport(e.geometry, Rt * Vec3::UnitZ()).h;
            down = superquadricSupport(e.geometry, -(Rt * Vec3::UnitZ())).h;
            side = superquadricSupport(e.geometry, Rt * Vec3::Unit(across)).h;
            volume = e.properties.volume;
        }
        g[i] = {p.x[i][axis], p.x[i].z() - down, p.x[i].z() + up, p.x[i].z(), volume};
        lo = std::min(lo, p.x[i][across] - side);
        hi = std::max(hi, p.x[i][across] + side);
    }
    if (depth) *depth = p.size() > 0 ? hi - lo : 0.0;
    return g;
}

HeapAngleFunction::HeapAngleFunction(const std::string& name, const Dict& d)
    : FunctionObject(name, d) {
    axis_ = d.getChoice("axis", {"x", "y"}, "x") == "x" ? 0 : 1;
    settings_.binWidth = d.getPositive("binWidth");
    depth_ = d.getNonNegative("depth", 0.0);
    const std::vector<double> fit =
        d.has("fitRange") ? d.getDoubleList("fitRange") : std::vector<double>{0.2, 0.8};
    if (fit.size() != 2 || !(fit[0] >= 0 && fit[0] < fit[1] && fit[1] <= 1))
        d.fail("fitRange", "two fractions of the heap height, 0 <= low < high <= 1");
    settings_.fitLow = fit[0], settings_.fitHigh = fit[1];
}

void HeapAngleFunction::start(const Simulation& sim, const std::filesystem::path& caseDir) {
    out_ = openDat(
        caseDir, sim.time(), "heap.dat",
        {"time", "angle", "angleLeft", "angleRight", "height", "packing", "binsLeft", "binsRight"});
}

void HeapAngleFunction::execute(const Simulation& sim) {
    double depth = 0;
    const std::vector<HeapGrain> g = heapGrains(sim.particles, axis_, &depth);
    if (depth_ > 0) depth = depth_;
    const HeapProfile h = measureHeap(g, settings_, depth);
    out_ << sim.time() << " " << h.angle << " " << h.angleLeft << " " << h.angleRight << " "
         << h.height << " " << h.packing << " " << h.binsLeft << " " << h.binsRight << "\n";
    out_.flush();
}

std::unique_ptr<FunctionObject> makeHeapAngleFunction(const std::string& name, const Dict& d) {
    return std::make_unique<HeapAngleFunction>(name, d);
}

} // namespace dem
