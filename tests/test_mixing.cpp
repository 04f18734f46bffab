// ctest-label: unit
// Mixing indices (functions/MixingIndex, functions/Mixing):
//   - a random mixture (each particle the tracer with probability 1/2, independently) gives
//     Lacey's M = 1 within its statistical band: with C cells of n particles the cells' variance
//     scatters by sqrt(2/C) of the random one, so M by sqrt(2/C) sr^2 / (s0^2 - sr^2);
//   - a layered bed whose layers meet on cell faces gives M = 0 and intensity 1 exactly;
//   - labels taken from the places at the start follow the particles (by id) when they move;
//   - the segregation index of two layers by size is their height difference over the mean;
//   - the fitted mixing rate of M = 1 - (1 - M0) exp(-k t) is k.
#include "TestSupport.hpp"

#include "core/Error.hpp"
#include "functions/FunctionObjectTable.hpp"
#include "functions/MixingIndex.hpp"
#include "io/Dict.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <random>

using namespace dem;
namespace fs = std::filesystem;

namespace {

std::unique_ptr<FunctionObject> function(const std::string& yaml) {
    return makeFunctionObject("mix", Dict(YAML::Load(yaml), "test.yaml", "functions.mix"));
}

/// A simulation with materials grain (0), wall (1), tracer (2) and no particles yet.
std::unique_ptr<Simulation> emptyBox() {
    auto s = demtest::makeSim(2500.0);
    s->materials.push_back({"tracer", 2500.0, 0.0, 0.25});
    s->lawIndex.assign(9, -1);
    demtest::setLinearLaw(*s, 1e4, 0.5, 0.0);
    LinearSpringDashpotParams law;
    law.kn = 1e4;
    for (int other : {0, 1, 2})
        s->setLaw(other, 2, std::make_unique<LinearSpringDashpot>(law));
    s->dt = 1e-4;
    s->skin = 0.001;
    return s;
}

const char* kGrid = "cells: {type: box, min: [0, 0, 0], max: [1, 1, 1], divisions: [10, 10, 1]}";

} // namespace

TEST(MixingIndex, RandomMixtureIsOneWithinItsBand) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int C = 100, n = 60;
    std::vector<double> count(C, n), tracer(C, 0.0);
    for (int c = 0; c < C; ++c)
        for (int k = 0; k < n; ++k)
            tracer[static_cast<std::size_t>(c)] += u(rng) < 0.5 ? 1.0 : 0.0;
    const MixingIndex m = mixingIndex(count, tracer, 10);
    EXPECT_EQ(m.cells, static_cast<std::size_t>(C));
    EXPECT_NEAR(m.fraction, 0.5, 0.02);
    const double band = std::sqrt(2.0 / C) * m.random / (m.segregated - m.random);
    EXPECT_NEAR(m.lacey, 1.0, 4.0 * band) << "band " << band;
    EXPECT_LT(m.intensity, 0.05);
}

TEST(MixingIndex, FitsTheMixingRate) {
    std::vector<double> t, m;
    for (int k = 0; k < 30; ++k) {
        t.push_back(0.1 * k);
        m.push_back(1.0 - 0.8 * std::exp(-2.0 * t.back()));
    }
    const MixingRate r = fitMixingRate(t, m);
    EXPECT_NEAR(r.rate, 2.0, 1e-9);
    EXPECT_NEAR(r.m0, 0.2, 1e-9);
    // the plateau (M >= 0.9, from t = ln(8)/2 = 1.04 s) is left out
    EXPECT_EQ(r.points, 11u);
}

TEST(Mixing, LayeredBedIsZeroAndShuffledLabelsNearOne) {
    auto s = emptyBox();
    // 6000 small beads (r 0.1 mm) at random in [0, 1]^2 x {0.5}
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int N = 6000;
    for (int k = 0; k < N; ++k) {
        const Vec3 x(u(rng), u(rng), 0.5);
        s->particles.addSphere(k, x.x() < 0.5 ? 2 : 0, 1e-4, 2500.0, x);
    }
    s->initialise();
    const fs::path dir = demtest::freshDir("mixing_layered");
    auto byMaterial =
        function(std::string("{type: mixing, property: material, tracer: tracer, ") + kGrid + "}");
    auto byLabel = function(std::string("{type: mixing, property: label, label: {point: [0.5, 0, "
                                        "0], normal: [-1, 0, 0]}, ") +
                            kGrid + "}");
    byMaterial->start(*s, dir / "a");
    byLabel->start(*s, dir / "b");
    byMaterial->maybeExecute(*s, true);
    byLabel->maybeExecute(*s, true);
    // shuffle the places: the materials go along, so both become a random mixture
    for (auto& x : s->particles.x)
        x = Vec3(u(rng), u(rng), 0.5);
    s->step();
    byMaterial->maybeExecute(*s);
    byLabel->maybeExecute(*s);
    byMaterial->end(*s);
    byLabel->end(*s);
    for (const char* sub : {"a", "b"}) {
        // time lacey intensity variance segregated random fraction cells particles
        const auto rows = demtest::readRows(dir / sub / "postProcessing/mix/0/mixing.dat");
        ASSERT_EQ(rows.size(), 2u) << sub; // the start and the step after the shuffle
        EXPECT_NEAR(rows[0][1], 0.0, 1e-12) << sub;
        EXPECT_NEAR(rows[0][2], 1.0, 1e-12) << sub;
        EXPECT_EQ(rows[0][7], 100.0);
        EXPECT_EQ(rows[0][8], N);
        const double band = std::sqrt(2.0 / 100) * rows[1][5] / (rows[1][4] - rows[1][5]);
        EXPECT_NEAR(rows[1][1], 1.0, 4.0 * band) << sub;
    }
    // the two tracers are the same particles
    EXPECT_EQ(demtest::readRows(dir / "a/postProcessing/mix/0/mixing.dat")[1],
              demtest::readRows(dir / "b/postProcessing/mix/0/mixing.dat")[1]);
}

TEST(Mixing, SegregationIndexBySize) {
    auto s = emptyBox();
    // small beads at heights 0.1 and 0.3, large at 0.7 and 0.9 (grid cells 0.5 wide in z)
    int id = 0;
    for (double z : {0.1, 0.3, 0.7, 0.9})
        for (int k = 0; k < 20; ++k)
            s->particles.addSphere(id++, 0, z < 0.5 ? 0.001 : 0.003, 2500.0,
                                   Vec3(0.05 * k + 0.025, 0.5, z));
    s->gravity = Vec3(0, 0, -9.81);
    s->initialise();
    auto f = function("{type: mixing, property: size, split: 0.004, cells: {type: box, min: [0, 0, "
                      "0], max: [1, 1, 1], divisions: [1, 1, 2]}, minParticles: 1}");
    const fs::path dir = demtest::freshDir("mixing_size");
    f->start(*s, dir);
    f->maybeExecute(*s, true);
    // heights from the lowest (0.1): small 0.1 on average, large 0.7, all 0.4
    const auto rows = demtest::readRows(dir / "postProcessing/mix/0/mixing.dat");
    ASSERT_EQ(rows.size(), 1u);
    ASSERT_EQ(rows[0].size(), 10u);
    EXPECT_NEAR(rows[0][9], (0.7 - 0.1) / 0.4, 1e-12);
    EXPECT_NEAR(rows[0][1], 0.0, 1e-12); // the layers are two cells
}

TEST(Mixing, BadInputNamesTheKey) {
    EXPECT_THROW(function(std::string("{type: mixing, property: colour, ") + kGrid + "}"),
                 CaseError);
    EXPECT_THROW(function("{type: mixing, property: size, split: 0.01, cells: {type: box, min: "
                          "[0,0,0], max: [1,1,1], divisions: [2, 0, 1]}}"),
                 CaseError);
    auto s = emptyBox();
    auto f =
        function(std::string("{type: mixing, property: material, tracer: sand, ") + kGrid + "}");
    try {
        f->start(*s, demtest::freshDir("mixing_bad"));
        FAIL() << "no error for an unknown material";
    } catch (const CaseError& e) {
        EXPECT_NE(std::string(e.what()).find("sand"), std::string::npos) << e.what();
    }
}
