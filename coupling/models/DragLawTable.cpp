#include "DragLaw.hpp"
#include "DragLaws.hpp"

#include <cmath>
#include <stdexcept>

namespace demfoam {

double schillerNaumannCd(double Re) {
    if (Re >= 1000.0) return 0.44;
    return 24.0 / Re * (1.0 + 0.15 * std::pow(Re, 0.687));
}

double stokesCoefficient(const DragInput& in) {
    return 3.0 * M_PI * in.mu * in.diameter;
}

const std::vector<std::pair<std::string, DragLawFactory>>& dragLawTable() {
    static const std::vector<std::pair<std::string, DragLawFactory>> table = {
        {"SchillerNaumann", [] { return std::make_unique<SchillerNaumannDrag>(); }},
        {"DiFelice", [] { return std::make_unique<DiFeliceDrag>(); }},
        {"Gidaspow", [] { return std::make_unique<GidaspowDrag>(); }},
        {"KochHill", [] { return std::make_unique<KochHillDrag>(); }},
        {"Beetstra", [] { return std::make_unique<BeetstraDrag>(); }},
    };
    return table;
}

std::unique_ptr<DragLaw> makeDragLaw(const std::string& name) {
    std::string known;
    for (const auto& [n, make] : dragLawTable()) {
        if (n == name) return make();
        known += (known.empty() ? "" : ", ") + n;
    }
    throw std::invalid_argument("unknown drag law '" + name + "'; expected one of: " + known);
}

} // namespace demfoam
