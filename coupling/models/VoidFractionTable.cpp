// The void-fraction models by name (constant/couplingProperties `voidFraction`): one row per
// model, its factory defined in the model's own file.
#include "VoidFractionModel.hpp"

namespace demfoam {

std::unique_ptr<VoidFractionModel> makeCentreVoidFraction(const ModelCoefficients&);
std::unique_ptr<VoidFractionModel> makeDividedVoidFraction(const ModelCoefficients&);
std::unique_ptr<VoidFractionModel> makeSmoothedVoidFraction(const ModelCoefficients&);

const ModelTable<VoidFractionFactory>& voidFractionTable() {
    static const ModelTable<VoidFractionFactory> table = {
        {"centre", makeCentreVoidFraction},
        {"divided", makeDividedVoidFraction},
        {"smoothed", makeSmoothedVoidFraction},
    };
    return table;
}

std::unique_ptr<VoidFractionModel> makeVoidFractionModel(const std::string& name,
                                                         const ModelCoefficients& coefficients) {
    return findModel(voidFractionTable(), name, "void-fraction model")(coefficients);
}

} // namespace demfoam
