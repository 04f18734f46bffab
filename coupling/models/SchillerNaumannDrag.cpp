// Isolated sphere: K = pi/8 d^2 rho Cd(Re) |u - v|, Cd of Schiller and Naumann. No crowding
// correction: for dilute flows and single particles.
#include "DragLaw.hpp"

#include <cmath>

namespace demfoam {

namespace {
class SchillerNaumannDrag final : public DragLaw {
  public:
    std::string name() const override { return "SchillerNaumann"; }
    double coefficient(const DragInput& in) const override;
};
} // namespace

double SchillerNaumannDrag::coefficient(const DragInput& in) const {
    const double Re = in.rho * in.slip * in.diameter / in.mu;
    // Re -> 0: Cd Re -> 24, so K -> 3 pi mu d (no division by a zero slip)
    if (Re < 1e-12) return stokesCoefficient(in);
    return M_PI / 8.0 * in.diameter * in.diameter * in.rho * schillerNaumannCd(Re) * in.slip;
}

std::unique_ptr<DragLaw> makeSchillerNaumannDrag() {
    return std::make_unique<SchillerNaumannDrag>();
}

} // namespace demfoam
