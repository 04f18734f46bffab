// ctest-label: unit
// The run-time selection tables of the coupling's models (coupling/models/ModelTable.hpp): every
// row builds a model that answers to its keyword, and an unknown keyword is refused with every
// name the table holds, taken from the table itself. Also the void-fraction models' coefficients
// (constant/couplingProperties' keys and defaults), read here from a plain map.
#include "DragLaw.hpp"
#include "VoidFractionModel.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

using namespace demfoam;

namespace {

/// Coefficients from a map, as couplingProperties would give them; a missing required key throws.
class MapCoefficients final : public ModelCoefficients {
  public:
    explicit MapCoefficients(std::map<std::string, double> values) : values_(std::move(values)) {}
    long integer(const std::string& key, long fallback) const override {
        const auto it = values_.find(key);
        return it == values_.end() ? fallback : static_cast<long>(it->second);
    }
    double number(const std::string& key) const override {
        const auto it = values_.find(key);
        if (it == values_.end()) throw std::invalid_argument(key + ": missing");
        return it->second;
    }

  private:
    std::map<std::string, double> values_;
};

/// The message of the std::invalid_argument that f throws ("" with a failure if none).
template <class F> std::string refusal(F f) {
    try {
        f();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    ADD_FAILURE() << "nothing was refused";
    return "";
}

/// Every name of the table, in its order, comma-separated, spelled out here from its rows.
template <class Table> std::string namesOf(const Table& table) {
    std::string names;
    for (const auto& row : table)
        names += (names.empty() ? "" : ", ") + row.first;
    return names;
}

} // namespace

TEST(ModelTables, EveryDragLawRowBuildsItsLaw) {
    std::set<std::string> seen;
    for (const auto& [name, make] : dragLawTable()) {
        EXPECT_TRUE(seen.insert(name).second) << "two rows named " << name;
        const std::unique_ptr<DragLaw> law = make();
        ASSERT_TRUE(law) << name;
        EXPECT_EQ(law->name(), name);
        EXPECT_EQ(makeDragLaw(name)->name(), name);
    }
    // the names user cases have (a new law adds a row; these stay)
    for (const char* name : {"SchillerNaumann", "DiFelice", "Gidaspow", "KochHill", "Beetstra"})
        EXPECT_EQ(seen.count(name), 1u) << name;
}

TEST(ModelTables, AnUnknownDragLawIsToldEveryNameInTheTable) {
    const std::string what = refusal([] { makeDragLaw("Stokes"); });
    EXPECT_EQ(what, "unknown drag law 'Stokes'; expected one of: " + namesOf(dragLawTable()));
    for (const auto& row : dragLawTable())
        EXPECT_NE(what.find(row.first), std::string::npos) << row.first;
}

TEST(ModelTables, EveryVoidFractionRowBuildsItsModel) {
    // smoothed requires its length; the others ignore it
    const MapCoefficients c({{"smoothingLength", 0.01}});
    std::set<std::string> seen;
    for (const auto& [name, make] : voidFractionTable()) {
        EXPECT_TRUE(seen.insert(name).second) << "two rows named " << name;
        const std::unique_ptr<VoidFractionModel> model = make(c);
        ASSERT_TRUE(model) << name;
        EXPECT_EQ(model->name(), name);
        EXPECT_EQ(makeVoidFractionModel(name, c)->name(), name);
    }
    for (const char* name : {"centre", "divided", "smoothed"})
        EXPECT_EQ(seen.count(name), 1u) << name;
}

TEST(ModelTables, AnUnknownVoidFractionModelIsToldEveryNameInTheTable) {
    const std::string what = refusal([] { makeVoidFractionModel("lumped", MapCoefficients({})); });
    EXPECT_EQ(what, "unknown void-fraction model 'lumped'; expected one of: " +
                        namesOf(voidFractionTable()));
    for (const auto& row : voidFractionTable())
        EXPECT_NE(what.find(row.first), std::string::npos) << row.first;
}

TEST(ModelTables, VoidFractionModelsKeepTheirKeysAndDefaults) {
    const MapCoefficients none({});
    const auto centre = makeVoidFractionModel("centre", none);
    EXPECT_EQ(centre->samplesPerDiameter(), VoidFractionModel::kCentreOnly);
    EXPECT_EQ(centre->smoothingLength(), 0.0);
    // divided: 3 points across by default, not smoothed
    EXPECT_EQ(makeVoidFractionModel("divided", none)->samplesPerDiameter(), 3);
    EXPECT_EQ(makeVoidFractionModel("divided", none)->smoothingLength(), 0.0);
    const MapCoefficients two({{"samplesPerDiameter", 2}, {"smoothingLength", 0.004}});
    EXPECT_EQ(makeVoidFractionModel("divided", two)->samplesPerDiameter(), 2);
    // smoothed: divided's sampling, then its length
    const auto smoothed = makeVoidFractionModel("smoothed", two);
    EXPECT_EQ(smoothed->samplesPerDiameter(), 2);
    EXPECT_EQ(smoothed->smoothingLength(), 0.004);
    EXPECT_EQ(makeVoidFractionModel("smoothed", MapCoefficients({{"smoothingLength", 0.01}}))
                  ->samplesPerDiameter(),
              3);
}

TEST(ModelTables, VoidFractionCoefficientsOutOfRangeAreRefusedByKey) {
    const std::string samples = refusal([] {
        makeVoidFractionModel("divided", MapCoefficients({{"samplesPerDiameter", 0}}));
    });
    EXPECT_EQ(samples, "samplesPerDiameter: expected >= 1, got 0");
    EXPECT_NE(refusal([] {
                  makeVoidFractionModel("smoothed", MapCoefficients({{"samplesPerDiameter", 0},
                                                                     {"smoothingLength", 0.01}}));
              }).find("samplesPerDiameter"),
              std::string::npos);
    EXPECT_EQ(refusal([] {
                  makeVoidFractionModel("smoothed", MapCoefficients({{"smoothingLength", -0.5}}));
              }),
              "smoothingLength: expected > 0 (m), got -0.5");
    // smoothed without its length: the reader's own error (OpenFOAM's, in demFoam)
    EXPECT_EQ(refusal([] { makeVoidFractionModel("smoothed", MapCoefficients({})); }),
              "smoothingLength: missing");
}
