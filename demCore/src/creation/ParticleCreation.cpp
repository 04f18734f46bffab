#include "creation/ParticleCreation.hpp"

#include "core/Error.hpp"
#include "io/Dict.hpp"
#include "io/DictKeys.hpp"
#include "io/NumberRows.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

namespace dem {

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
        // clamped before conversion: a region 1e15 m wide would overflow an int (found by the
        // fuzzer). Clamping keeps neighbours in the same or adjacent cells, so the search
        // stays complete; only far beyond it do points share cells
        auto index = [&](double c) {
            constexpr double kMax = 1 << 30;
            const double f = std::floor(c / h_);
            return static_cast<int>(f > kMax ? kMax : f < -kMax ? -kMax : f == f ? f : 0.0);
        };
        return Eigen::Vector3i(index(x.x()), index(x.y()), index(x.z()));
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
            const std::optional<Vec3> c = req.region.randomPoint(g.r, rng);
            if (!c)
                throw CaseError(where + ": the region holds no particle of diameter " +
                                shortNumber(2 * g.r) + " m whole (10,000 random points tried): " +
                                "it is smaller or thinner than the particles");
            if (grid.free(*c, g.r, rMax)) {
                add(g, *c);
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
