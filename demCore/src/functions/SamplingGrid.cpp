#include "functions/SamplingGrid.hpp"

#include "core/Machine.hpp"
#include "io/Dict.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace dem {

namespace {
std::array<int, 3> readDivisions(const Dict& d) {
    const std::vector<double> v = d.getDoubleList("divisions");
    std::array<int, 3> n{};
    if (v.size() != 3) d.fail("divisions", "three whole numbers of cells, each 1 or more");
    for (int k = 0; k < 3; ++k) {
        if (!(v[static_cast<std::size_t>(k)] >= 1.0) || v[static_cast<std::size_t>(k)] > 1e6 ||
            std::floor(v[static_cast<std::size_t>(k)]) != v[static_cast<std::size_t>(k)])
            d.fail("divisions", "three whole numbers of cells, each 1 or more");
        n[static_cast<std::size_t>(k)] = static_cast<int>(v[static_cast<std::size_t>(k)]);
    }
    // a cell's sums take some tens of bytes: the grid may take at most a quarter of the memory
    const double memory = physicalMemoryBytes();
    const double most = memory > 0 ? std::min(1e8, memory / 4 / 64) : 1e8;
    if (static_cast<double>(n[0]) * n[1] * n[2] > most)
        d.fail("divisions", "at most " + std::to_string(static_cast<long long>(most)) +
                                " cells in all (1e8, and a quarter of this machine's memory at " +
                                "64 B a cell)");
    return n;
}
} // namespace

SamplingGrid SamplingGrid::box(const Vec3& lo, const Vec3& hi, const std::array<int, 3>& n) {
    SamplingGrid g;
    g.lo_ = lo, g.hi_ = hi, g.n_ = n;
    return g;
}

SamplingGrid SamplingGrid::cylinder(const Vec3& origin, const Vec3& axis, double radius,
                                    double length, const std::array<int, 3>& n) {
    SamplingGrid g;
    g.cylindrical_ = true;
    g.origin_ = origin, g.axis_ = axis.normalized(), g.radius_ = radius, g.length_ = length;
    g.n_ = n;
    // sectors are counted from e1, a fixed direction across the axis
    const Vec3 trial = std::abs(g.axis_.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    g.e1_ = (trial - trial.dot(g.axis_) * g.axis_).normalized();
    g.e2_ = g.axis_.cross(g.e1_);
    return g;
}

SamplingGrid SamplingGrid::read(const Dict& d) {
    const std::string type = d.getChoice("type", {"box", "cylinder"});
    const std::array<int, 3> n = readDivisions(d);
    if (type == "box") {
        const Vec3 lo = d.getVec3("min"), hi = d.getVec3("max");
        if (!((hi - lo).minCoeff() > 0)) d.fail("max", "max > min in every direction");
        d.rejectUnknown({"type", "min", "max", "divisions"});
        return box(lo, hi, n);
    }
    const Vec3 axis = d.getVec3("axis");
    if (!(axis.norm() > 0.0)) d.fail("axis", "a non-zero vector");
    SamplingGrid g =
        cylinder(d.getVec3("origin"), axis, d.getPositive("radius"), d.getPositive("length"), n);
    d.rejectUnknown({"type", "origin", "axis", "radius", "length", "divisions"});
    return g;
}

int SamplingGrid::cellOf(const Vec3& x) const {
    std::array<double, 3> u{}; // the point's place in the grid, each in [0, 1)
    if (!cylindrical_) {
        for (int k = 0; k < 3; ++k)
            u[static_cast<std::size_t>(k)] = (x[k] - lo_[k]) / (hi_[k] - lo_[k]);
    } else {
        const Vec3 r = x - origin_;
        const double a = r.dot(axis_);
        const double s = r.dot(e1_), t = r.dot(e2_);
        u[0] = std::sqrt(s * s + t * t) / radius_;
        double theta = std::atan2(t, s) / (2.0 * kPi);
        u[1] = theta < 0.0 ? theta + 1.0 : theta;
        u[2] = a / length_;
    }
    int c = 0;
    for (int k = 2; k >= 0; --k) {
        const double uk = u[static_cast<std::size_t>(k)];
        if (!(uk >= 0.0 && uk < 1.0)) return -1;
        const int nk = n_[static_cast<std::size_t>(k)];
        c = c * nk + std::min(nk - 1, static_cast<int>(uk * nk));
    }
    return c;
}

void SamplingGrid::clip(int k, double u0, double u1, int& lo, int& hi) const {
    const int n = n_[static_cast<std::size_t>(k)];
    // centres at (i + 1/2) / n
    lo = std::max(0, static_cast<int>(std::floor(u0 * n - 0.5)));
    hi = std::min(n - 1, static_cast<int>(std::ceil(u1 * n - 0.5)));
}

Vec3 SamplingGrid::cellCentre(int c) const {
    const int i = c % n_[0], j = (c / n_[0]) % n_[1], k = c / (n_[0] * n_[1]);
    const double u0 = (i + 0.5) / n_[0], u1 = (j + 0.5) / n_[1], u2 = (k + 0.5) / n_[2];
    if (!cylindrical_) return lo_ + Vec3(u0, u1, u2).cwiseProduct(hi_ - lo_);
    const double rho = u0 * radius_, theta = 2.0 * kPi * u1;
    return origin_ + u2 * length_ * axis_ + rho * (std::cos(theta) * e1_ + std::sin(theta) * e2_);
}

double SamplingGrid::cellVolume(int c) const {
    if (!cylindrical_) return (hi_ - lo_).prod() / cellCount();
    const int ring = c % n_[0];
    const double r0 = radius_ * ring / n_[0], r1 = radius_ * (ring + 1) / n_[0];
    return kPi * (r1 * r1 - r0 * r0) * length_ / (n_[1] * n_[2]);
}

} // namespace dem
