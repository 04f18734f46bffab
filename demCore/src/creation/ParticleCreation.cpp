#include "creation/ParticleCreation.hpp"

#include "core/Error.hpp"
#include "io/Dict.hpp"
#include "io/NumberRows.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

namespace dem {

// ---------------------------------------------------------------- size distributions
SizeDistribution SizeDistribution::fixed(double diameter) {
    SizeDistribution s;
    s.kind_ = Kind::Fixed;
    s.a_ = s.min_ = s.max_ = diameter;
    return s;
}

SizeDistribution SizeDistribution::read(const Dict& d, bool sizes) {
    SizeDistribution s;
    const std::string kind = d.getChoice(
        "distribution", {"fixed", "uniform", "normal", "logNormal", "rosinRammler", "table"});
    if (kind == "fixed") {
        s = fixed(d.getPositive("value"));
    } else if (kind == "uniform") {
        s.kind_ = Kind::Uniform;
        s.min_ = d.getPositive("min");
        s.max_ = d.getPositive("max");
    } else if (kind == "normal" || kind == "logNormal") {
        s.kind_ = kind == "normal" ? Kind::Normal : Kind::LogNormal;
        s.a_ = d.getPositive("mean");
        s.b_ = d.getPositive("std");
        s.min_ = d.getPositive("min");
        s.max_ = d.getPositive("max");
    } else if (kind == "rosinRammler") {
        s.kind_ = Kind::RosinRammler;
        s.a_ = d.getPositive("d63"); // size below which 63.2 % of the mass lies
        s.b_ = d.getPositive("spread");
        s.min_ = d.getPositive("min");
        s.max_ = d.getPositive("max");
    } else {
        s.kind_ = Kind::Table;
        s.sizes_ = d.getDoubleList("sizes");
        const std::vector<double> massFrac = d.getDoubleList("massFractions");
        if (s.sizes_.empty() || massFrac.size() != s.sizes_.size())
            d.fail("massFractions", "one mass fraction per entry of 'sizes'");
        double sum = 0;
        for (std::size_t k = 0; k < s.sizes_.size(); ++k) {
            if (!(s.sizes_[k] > 0)) d.fail("sizes", "positive diameters");
            if (!(massFrac[k] >= 0)) d.fail("massFractions", "fractions >= 0");
            sum += massFrac[k] / std::pow(s.sizes_[k], 3); // by number
        }
        if (!(sum > 0)) d.fail("massFractions", "at least one positive fraction");
        double c = 0;
        for (std::size_t k = 0; k < s.sizes_.size(); ++k) {
            c += massFrac[k] / std::pow(s.sizes_[k], 3) / sum;
            s.cumulative_.push_back(c);
        }
        s.min_ = *std::min_element(s.sizes_.begin(), s.sizes_.end());
        s.max_ = *std::max_element(s.sizes_.begin(), s.sizes_.end());
    }
    if (s.min_ > s.max_) d.fail("max", "max >= min");
    if (sizes && s.max_ > 20.0 * s.min_ && kind != "fixed")
        d.failHere("size ratio max/min above 20 is outside the tested range of the neighbour "
                   "search");
    d.rejectUnknown();
    return s;
}

double SizeDistribution::sample(std::mt19937_64& rng) const {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    switch (kind_) {
    case Kind::Fixed:
        return a_;
    case Kind::Uniform:
        return min_ + (max_ - min_) * u(rng);
    case Kind::Normal:
    case Kind::LogNormal: {
        // truncated by rejection; the parameters are of the diameter itself
        const double sigma2 = std::log(1.0 + b_ * b_ / (a_ * a_));
        std::normal_distribution<double> nn(a_, b_);
        std::lognormal_distribution<double> ln(std::log(a_) - 0.5 * sigma2, std::sqrt(sigma2));
        for (int k = 0; k < 100000; ++k) {
            const double d = kind_ == Kind::Normal ? nn(rng) : ln(rng);
            if (d >= min_ && d <= max_) return d;
        }
        return std::clamp(a_, min_, max_);
    }
    case Kind::RosinRammler: {
        // mass CDF F(d) = 1 - exp(-(d/d63)^n); sample by mass then convert to number weight
        // by rejection with weight (min/d)^3
        for (int k = 0; k < 1000000; ++k) {
            const double d = a_ * std::pow(-std::log(1.0 - u(rng)), 1.0 / b_);
            if (d < min_ || d > max_) continue;
            if (u(rng) <= std::pow(min_ / d, 3)) return d;
        }
        return min_;
    }
    case Kind::Table: {
        const double r = u(rng);
        for (std::size_t k = 0; k < sizes_.size(); ++k)
            if (r <= cumulative_[k]) return sizes_[k];
        return sizes_.back();
    }
    }
    return a_;
}

// ---------------------------------------------------------------- regions
Region Region::box(const Vec3& lo, const Vec3& hi) {
    Region r;
    r.kind_ = Kind::Box;
    r.lo_ = lo;
    r.hi_ = hi;
    return r;
}

Region Region::read(const Dict& d) {
    const std::string kind = d.getChoice("type", {"box", "cylinder"});
    Region r;
    if (kind == "box") {
        r = box(d.getVec3("min"), d.getVec3("max"));
        if (!((r.hi_ - r.lo_).minCoeff() > 0)) d.fail("max", "max > min in every direction");
    } else {
        r.kind_ = Kind::Cylinder;
        r.base_ = d.getVec3("base");
        r.axis_ = d.getVec3("axis");
        if (!(r.axis_.norm() > 0)) d.fail("axis", "a non-zero direction");
        r.axis_.normalize();
        r.radius_ = d.getPositive("radius");
        r.length_ = d.getPositive("length");
        const Vec3 top = r.base_ + r.length_ * r.axis_;
        r.lo_ = r.base_.cwiseMin(top) - Vec3::Constant(r.radius_);
        r.hi_ = r.base_.cwiseMax(top) + Vec3::Constant(r.radius_);
    }
    d.rejectUnknown();
    return r;
}

double Region::volume() const {
    if (kind_ == Kind::Box) return (hi_ - lo_).prod();
    return kPi * radius_ * radius_ * length_;
}

bool Region::fits(const Vec3& x, double r) const {
    if (kind_ == Kind::Box) return (x - lo_).minCoeff() >= r && (hi_ - x).minCoeff() >= r;
    const Vec3 rel = x - base_;
    const double s = rel.dot(axis_);
    return s >= r && s <= length_ - r && (rel - s * axis_).norm() <= radius_ - r;
}

Vec3 Region::randomPoint(double r, std::mt19937_64& rng) const {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < 10000; ++k) {
        Vec3 x;
        for (int a = 0; a < 3; ++a)
            x[a] = lo_[a] + r + (hi_[a] - lo_[a] - 2 * r) * u(rng);
        if (fits(x, r)) return x;
    }
    return 0.5 * (lo_ + hi_);
}

// ---------------------------------------------------------------- filling
namespace {

/// Hash grid of placed spheres for overlap checks during insertion.
class PlacementGrid {
  public:
    explicit PlacementGrid(double cell) : h_(cell) {}
    void add(const Vec3& x, double r) {
        items_[key(cell(x))].push_back(pts_.size());
        pts_.push_back(x);
        rad_.push_back(r);
    }
    bool free(const Vec3& x, double r, double rMax) const {
        const Eigen::Vector3i c = cell(x);
        const int reach = static_cast<int>(std::ceil((r + rMax) / h_));
        for (int dz = -reach; dz <= reach; ++dz)
            for (int dy = -reach; dy <= reach; ++dy)
                for (int dx = -reach; dx <= reach; ++dx) {
                    auto it = items_.find(key(c + Eigen::Vector3i(dx, dy, dz)));
                    if (it == items_.end()) continue;
                    for (std::size_t k : it->second) {
                        const double s = r + rad_[k];
                        if ((pts_[k] - x).squaredNorm() < s * s) return false;
                    }
                }
        return true;
    }

  private:
    Eigen::Vector3i cell(const Vec3& x) const {
        return Eigen::Vector3i(static_cast<int>(std::floor(x.x() / h_)),
                               static_cast<int>(std::floor(x.y() / h_)),
                               static_cast<int>(std::floor(x.z() / h_)));
    }
    static long long key(const Eigen::Vector3i& c) {
        return (static_cast<long long>(c.x()) * 73856093LL) ^
               (static_cast<long long>(c.y()) * 19349663LL) ^
               (static_cast<long long>(c.z()) * 83492791LL);
    }
    double h_;
    std::vector<Vec3> pts_;
    std::vector<double> rad_;
    std::unordered_map<long long, std::vector<std::size_t>> items_;
};

} // namespace

namespace {

/// A number of the case file that may also be a distribution block.
SizeDistribution numberOrDistribution(const Dict& d, const std::string& key, double fallback,
                                      double lo, double hi) {
    SizeDistribution s = SizeDistribution::fixed(fallback);
    if (d.isMap(key))
        s = SizeDistribution::read(d.sub(key), false);
    else if (d.has(key))
        s = SizeDistribution::fixed(d.getInRange(key, lo, hi));
    if (s.minDiameter() < lo || s.maxDiameter() > hi) {
        std::ostringstream m;
        m << "a distribution whose values stay in [" << lo << ", " << hi << "] (it spans "
          << s.minDiameter() << " to " << s.maxDiameter() << ")";
        d.fail(key, m.str());
    }
    return s;
}

} // namespace

ShapeDistribution ShapeDistribution::read(const Dict& d) {
    ShapeDistribution s;
    s.superquadric_ = d.getChoice("type", {"sphere", "superquadric"}) == "superquadric";
    if (!s.superquadric_) {
        d.rejectUnknown();
        return s;
    }
    // exponents: tested to 10 (docs/models/superquadric.md); Superquadric accepts up to 50
    if (d.has("exponent") && (d.has("exponentAxial") || d.has("exponentRadial")))
        d.fail("exponent", "either 'exponent' (Cleary's m) or 'exponentAxial' and "
                           "'exponentRadial', not both");
    if (d.has("exponentAxial") || d.has("exponentRadial")) {
        for (const auto& [k, other] :
             {std::pair<std::string, std::string>{"exponentAxial", "exponentRadial"},
              {"exponentRadial", "exponentAxial"}})
            if (d.has(k) && !d.has(other))
                d.fail(k, "'" + other +
                              "' beside it: the two-exponent form needs both "
                              "(exponentAxial n1 between z and the xy plane, exponentRadial n2 "
                              "within it)");
        s.twoExponents_ = true;
        s.n1_ = numberOrDistribution(d, "exponentAxial", 2.0, 2.0, 50.0);
        s.n2_ = numberOrDistribution(d, "exponentRadial", 2.0, 2.0, 50.0);
    } else {
        s.n1_ = numberOrDistribution(d, "exponent", 2.0, 2.0, 50.0);
    }
    s.b_ = numberOrDistribution(d, "aspectRatioB", 1.0, 0.1, 10.0);
    s.c_ = numberOrDistribution(d, "aspectRatioC", 1.0, 0.1, 10.0);
    if (d.isMap("orientation")) {
        const Dict o = d.sub("orientation");
        const Vec3 axis = o.getVec3("axis");
        if (!(axis.norm() > 0)) o.fail("axis", "a non-zero vector");
        s.randomOrientation_ = false;
        s.fixed_ = Quat(Eigen::AngleAxisd(o.getDouble("angle") * kPi / 180.0, axis.normalized()));
        o.rejectUnknown();
    } else {
        s.randomOrientation_ = d.getChoice("orientation", {"random"}, "random") == "random";
    }
    d.rejectUnknown();
    return s;
}

Superquadric ShapeDistribution::sample(double d, std::mt19937_64& rng) const {
    const double n1 = n1_.sample(rng);
    const double n2 = twoExponents_ ? n2_.sample(rng) : n1;
    const double b = b_.sample(rng), c = c_.sample(rng);
    return superquadricOfEquivalentDiameter(d, b, c, n1, n2);
}

Quat ShapeDistribution::orientation(std::mt19937_64& rng) const {
    if (!randomOrientation_) return fixed_;
    // uniform on the rotation group: a normalised 4D Gaussian
    std::normal_distribution<double> n(0.0, 1.0);
    Quat q(n(rng), n(rng), n(rng), n(rng));
    return q.normalized();
}

std::size_t fillRegion(ParticleStore& p, const FillRequest& req, std::mt19937_64& rng,
                       const std::string& where) {
    // draw the sizes (volume-equivalent diameters) first: by count, or until the target solid
    // volume is reached; then each one's shape
    std::vector<double> diam;
    if (req.count > 0) {
        for (std::size_t k = 0; k < req.count; ++k)
            diam.push_back(req.sizes.sample(rng));
    } else {
        const double target = req.packing * req.region.volume();
        double vol = 0;
        while (vol < target) {
            const double d = req.sizes.sample(rng);
            diam.push_back(d);
            vol += kPi / 6.0 * d * d * d;
            if (diam.size() > 50000000)
                throw CaseError(where + ": more than 5e7 particles requested");
        }
    }
    struct Grain {
        double r; ///< radius for placement: the sphere's, or the shape's bounding radius
        double d;
        Superquadric shape;
        ShapeProperties props;
    };
    std::vector<Grain> grains;
    grains.reserve(diam.size());
    // a shape's properties take a surface search; grains of one form (exponents and aspect
    // ratios) differ only in scale, so each form is searched once at unit size
    std::map<std::array<double, 4>, ShapeProperties> unitForms;
    for (double d : diam) {
        Grain g{0.5 * d, d, {}, {}};
        if (!req.shapes.spheres()) {
            g.shape = req.shapes.sample(d, rng);
            const double a = g.shape.halfAxes.x();
            const std::array<double, 4> form{g.shape.halfAxes.y() / a, g.shape.halfAxes.z() / a,
                                             g.shape.n1, g.shape.n2};
            auto it = unitForms.find(form);
            if (it == unitForms.end())
                it = unitForms
                         .emplace(form,
                                  shapeProperties({g.shape.halfAxes / a, g.shape.n1, g.shape.n2}))
                         .first;
            g.props = scaledProperties(it->second, a);
            g.r = g.props.boundingRadius;
        }
        grains.push_back(g);
    }
    // big ones first: they are the hard ones to fit
    std::sort(grains.begin(), grains.end(),
              [](const Grain& a, const Grain& b) { return a.r > b.r; });
    const double dMax = grains.empty() ? 0 : 2.0 * grains.front().r;
    PlacementGrid grid(std::max(dMax, 1e-12));
    double rMaxExisting = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        grid.add(p.x[i], p.radius[i]);
        rMaxExisting = std::max(rMaxExisting, p.radius[i]);
    }
    const double rMax = std::max(0.5 * dMax, rMaxExisting);
    std::size_t added = 0;
    auto add = [&](const Grain& g, const Vec3& c) {
        grid.add(c, g.r);
        if (req.shapes.spheres())
            p.addSphere(p.nextId(), req.material, g.r, req.density, c, req.velocity);
        else
            p.addSuperquadric(p.nextId(), req.material, g.shape, req.density, c,
                              req.shapes.orientation(rng), req.velocity, Vec3::Zero(), &g.props);
        ++added;
    };

    if (req.lattice) {
        // jittered cubic lattice with spacing just above the largest (bounding) diameter
        const double a = 1.02 * dMax;
        std::uniform_real_distribution<double> jit(-0.005 * a, 0.005 * a);
        const Vec3 lo = req.region.lo(), hi = req.region.hi();
        std::size_t k = 0;
        for (double z = lo.z() + 0.5 * a; z < hi.z() && k < grains.size(); z += a)
            for (double y = lo.y() + 0.5 * a; y < hi.y() && k < grains.size(); y += a)
                for (double x = lo.x() + 0.5 * a; x < hi.x() && k < grains.size(); x += a) {
                    const Vec3 c(x + jit(rng), y + jit(rng), z + jit(rng));
                    const double r = grains[k].r;
                    if (!req.region.fits(c, r) || !grid.free(c, r, rMax)) continue;
                    add(grains[k++], c);
                }
        if (k < grains.size())
            throw CaseError(where + ": the lattice holds only " + std::to_string(k) + " of the " +
                            std::to_string(grains.size()) +
                            " particles requested; enlarge the region or lower 'packing'/'count'");
        return added;
    }

    for (const Grain& g : grains) {
        bool placed = false;
        for (int attempt = 0; attempt < 2000 && !placed; ++attempt) {
            const Vec3 c = req.region.randomPoint(g.r, rng);
            if (req.region.fits(c, g.r) && grid.free(c, g.r, rMax)) {
                add(g, c);
                placed = true;
            }
        }
        if (!placed)
            throw CaseError(where + ": could only place " + std::to_string(added) + " of " +
                            std::to_string(grains.size()) +
                            " particles without overlap (random insertion jams near a solid "
                            "fraction of 0.3); lower 'packing', enlarge the region, or set "
                            "'arrangement: lattice'");
    }
    return added;
}

std::size_t readParticleFile(ParticleStore& p, const std::string& file, int material,
                             double density) {
    std::size_t added = 0;
    for (const NumberRow& row : readNumberRows(file, "particle file", "numbers")) {
        const std::vector<double>& v = row.values;
        if (v.size() != 4 && v.size() != 7)
            throw CaseError(rowWhere(file, row) +
                            "expected 4 columns (x y z diameter) or 7 (… vx vy vz), got " +
                            std::to_string(v.size()));
        if (!(v[3] > 0)) throw CaseError(rowWhere(file, row) + "diameter must be positive");
        const Vec3 vel = v.size() == 7 ? Vec3(v[4], v[5], v[6]) : Vec3::Zero();
        p.addSphere(p.nextId(), material, 0.5 * v[3], density, Vec3(v[0], v[1], v[2]), vel);
        ++added;
    }
    return added;
}

} // namespace dem
