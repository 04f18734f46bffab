// Per-triangle wall stresses and dissipation (functions/WallStresses): a resting bed loads its
// floor with its weight; a bounce dissipates on the wall what restitution takes,
// 1/2 m v^2 (1 - e^2); a sliding sphere's shear power is the friction force times the slip speed;
// the output opens as XDMF/HDF5 with the mesh and its fields.
#include "TestSupport.hpp"

#include "core/Error.hpp"
#include "functions/WallStresses.hpp"
#include "io/Dict.hpp"
#include "walls/PrimitiveWalls.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <numeric>

using namespace dem;
namespace fs = std::filesystem;

namespace {

WallStressesFunction stressFunction(const std::string& yaml) {
    return WallStressesFunction("stresses",
                                Dict(YAML::Load(yaml), "test.yaml", "functions.stresses"));
}

double sumTimesArea(const std::vector<double>& field, const std::vector<double>& area) {
    double s = 0.0;
    for (std::size_t e = 0; e < field.size(); ++e)
        s += field[e] * area[e];
    return s;
}

/// Starts f in dir as the run driver does: watching the contacts, with a record at the start
/// time.
void begin(WallStressesFunction& f, Simulation& sim, const fs::path& dir) {
    f.start(sim, dir);
    sim.addObserver(f.contactObserver());
    f.maybeExecute(sim, true);
}

/// Steps sim and the function until time t.
void runTo(Simulation& sim, WallStressesFunction& f, double t) {
    while (sim.time() < t - 0.5 * sim.dt) {
        sim.step();
        f.maybeExecute(sim);
    }
}

} // namespace

TEST(WallStresses, RestingBedLoadsItsFloorWithItsWeight) {
    // frictionless spheres in a frictionless square pen on a tessellated floor: the sides carry
    // no weight, so the time-averaged normal stress integrated over the floor is the bed's weight
    // (to the change of the bed's momentum over the window, which settling makes negligible)
    auto s = demtest::makeSim(2500.0);
    s->gravity = Vec3(0, 0, -9.81);
    demtest::setLinearLaw(*s, 2e4, 0.3, 0.0);
    const double L = 0.05;
    s->walls.push_back(std::make_unique<MeshWall>(
        "floor", 1, Motion{}, TriangleMesh(demtest::tessellatedPlane(0, L, 0, L, 8, 8))));
    for (const auto& [p, n] : std::vector<std::pair<Vec3, Vec3>>{{Vec3(0, 0, 0), Vec3::UnitX()},
                                                                 {Vec3(L, 0, 0), -Vec3::UnitX()},
                                                                 {Vec3(0, 0, 0), Vec3::UnitY()},
                                                                 {Vec3(0, L, 0), -Vec3::UnitY()}})
        s->walls.push_back(std::make_unique<PlaneWall>("side", 1, Motion{}, p, n));
    std::mt19937_64 rng(7);
    FillRequest req;
    req.region = Region::box(Vec3(0, 0, 0.003), Vec3(L, L, 0.03));
    req.sizes = SizeDistribution::fixed(0.005);
    req.density = 2500.0;
    req.count = 150;
    fillRegion(s->particles, req, rng, "test");
    s->dt = s->minCollisionTime(1.0) / 20.0;
    s->skin = 0.0005;
    s->initialise();

    const fs::path dir = demtest::freshDir("wallStresses_bed");
    auto f = stressFunction("{type: wallStresses, interval: 0.1, walls: [floor]}");
    begin(f, *s, dir);
    runTo(*s, f, 0.3); // settle; records at 0.1 .. 0.3
    runTo(*s, f, 0.4); // one record averaged over the settled bed
    f.end(*s);
    const auto& rec = f.lastRecord(0);
    double weight = 0.0;
    for (const double m : s->particles.mass)
        weight += m * 9.81;
    EXPECT_NEAR(sumTimesArea(rec.normalStress, rec.area), weight, 0.01 * weight);
    // the traction is the same load as a vector, straight down; no shear without friction
    std::vector<double> tz(rec.area.size());
    for (std::size_t e = 0; e < tz.size(); ++e)
        tz[e] = rec.traction[3 * e + 2];
    EXPECT_NEAR(sumTimesArea(tz, rec.area), -weight, 0.01 * weight);
    EXPECT_LT(sumTimesArea(rec.shearStress, rec.area), 1e-6 * weight);
    // the load is spread over the floor: most triangles carry some
    const auto loaded = std::count_if(rec.normalStress.begin(), rec.normalStress.end(),
                                      [](double p) { return p > 0.0; });
    EXPECT_GT(loaded, static_cast<long>(rec.area.size() / 2));
    // and the records are on disk, indexed
    const fs::path out = dir / "postProcessing/stresses/0";
    EXPECT_TRUE(fs::exists(out / "floor.xdmf"));
    const std::string xdmf = demtest::readText(out / "floor.xdmf");
    std::size_t grids = 0;
    for (auto k = xdmf.find("<Time "); k != std::string::npos; k = xdmf.find("<Time ", k + 1))
        ++grids;
    EXPECT_EQ(grids, 4u);
    EXPECT_NE(xdmf.find("Center=\"Cell\""), std::string::npos);
}

TEST(WallStresses, BounceDissipatesWhatRestitutionTakesOnTheTrianglesItHits) {
    // no gravity: a sphere flies at a tessellated wall at v0 and leaves at e v0. All of the lost
    // kinetic energy is normal damping, booked on the triangle under the contact
    for (const double e : {0.3, 0.7}) {
        auto s = demtest::makeSim(2500.0);
        demtest::setLinearLaw(*s, 1e5, e, 0.4);
        s->walls.push_back(std::make_unique<MeshWall>(
            "wall", 1, Motion{},
            TriangleMesh(demtest::tessellatedPlane(-0.05, 0.05, -0.05, 0.05, 10, 10))));
        const double r = 0.004, v0 = 1.5;
        // aimed at a vertex-rich spot off the cells' symmetry lines
        s->particles.addSphere(0, 0, r, 2500.0, Vec3(0.0013, 0.0021, r + 0.002));
        s->particles.v[0] = Vec3(0, 0, -v0);
        s->dt = s->minCollisionTime(1.0) / 50.0;
        s->skin = 0.001;
            s->initialise();
        const fs::path dir = demtest::freshDir("wallStresses_bounce");
        auto f = stressFunction("{type: wallStresses, interval: 0.01}");
        begin(f, *s, dir);
        runTo(*s, f, 0.01);
        f.end(*s);
        const double m = s->particles.mass[0];
        ASSERT_GT(s->particles.v[0].z(), 0.0) << "the sphere bounced";
        const double lost = 0.5 * m * v0 * v0 * (1.0 - e * e);
        const auto& rec = f.lastRecord(0);
        const double impact = sumTimesArea(rec.impactEnergy, rec.area);
        EXPECT_NEAR(impact, lost, 0.01 * lost) << "e " << e;
        // and it equals the kinetic energy the sphere lost in this run (its own restitution)
        const double vOut = s->particles.v[0].z();
        EXPECT_NEAR(impact, 0.5 * m * (v0 * v0 - vOut * vOut), 0.005 * lost) << "e " << e;
        EXPECT_LT(sumTimesArea(rec.shearEnergy, rec.area), 1e-9 * lost);
        // booked on the triangles right under the impact point only
        for (std::size_t t = 0; t < rec.area.size(); ++t) {
            if (rec.impactEnergy[t] == 0.0) continue;
            const auto& mesh = static_cast<const MeshWall&>(*s->walls[0]).mesh();
            const auto& tri = mesh.triangle(t);
            const Vec3 c = (mesh.vertex(tri[0]) + mesh.vertex(tri[1]) + mesh.vertex(tri[2])) / 3.0;
            EXPECT_LT((c - Vec3(0.0013, 0.0021, 0)).norm(), 0.01) << "triangle " << t;
        }
    }
}

TEST(WallStresses, SlidingSphereShearPowerIsFrictionTimesSlipSpeed) {
    // mu below 2/7 tan(theta): the sphere slides the whole way, its slip speed growing as
    // g (sin - 7/2 mu cos) t while friction mu m g cos(theta) does work against it, so the shear
    // energy dissipated by T is mu m g cos * 1/2 g (sin - 7/2 mu cos) T^2
    const double theta = 20.0 * kPi / 180.0, mu = 0.05, g = 9.81, T = 0.1;
    auto s = demtest::incline(true, theta, mu, 0.002);
    s->initialise();
    const fs::path dir = demtest::freshDir("wallStresses_slide");
    auto f = stressFunction("{type: wallStresses, interval: 0.05}");
    begin(f, *s, dir);
    runTo(*s, f, T);
    f.end(*s);
    const double m = s->particles.mass[0];
    const double expected = mu * m * g * std::cos(theta) * 0.5 * g *
                            (std::sin(theta) - 3.5 * mu * std::cos(theta)) * T * T;
    const auto& rec = f.lastRecord(0);
    EXPECT_NEAR(sumTimesArea(rec.shearEnergy, rec.area), expected, 0.02 * expected);
    // the mean normal stress over the last window carries the weight's normal part
    const double normal = m * g * std::cos(theta);
    EXPECT_NEAR(sumTimesArea(rec.normalStress, rec.area), normal, 0.01 * normal);
    // and the mean shear stress its friction
    EXPECT_NEAR(sumTimesArea(rec.shearStress, rec.area), mu * normal, 0.02 * mu * normal);
    // one contact at a time, on average over the window
    EXPECT_NEAR(std::accumulate(rec.contacts.begin(), rec.contacts.end(), 0.0), 1.0, 1e-9);
}

TEST(WallStresses, RefusesWallsThatAreNotMeshes) {
    auto s = demtest::makeSim(2500.0);
    s->walls.push_back(
        std::make_unique<PlaneWall>("ground", 1, Motion{}, Vec3::Zero(), Vec3::UnitZ()));
    s->initialise();
    auto named = stressFunction("{type: wallStresses, walls: [ground]}");
    try {
        named.start(*s, demtest::freshDir("wallStresses_refuse"));
        FAIL() << "a plane wall was accepted";
    } catch (const CaseError& err) {
        EXPECT_NE(std::string(err.what()).find("wall 'ground' is a plane wall"), std::string::npos)
            << err.what();
    }
    auto all = stressFunction("{type: wallStresses}");
    EXPECT_THROW(all.start(*s, demtest::freshDir("wallStresses_refuse")), CaseError);
}
