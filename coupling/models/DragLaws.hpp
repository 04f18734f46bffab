// The drag laws of dragLawTable(); each is defined in its own file (docs/models/drag.md).
#pragma once

#include "DragLaw.hpp"

namespace demfoam {

/// Isolated sphere: K = pi/8 d^2 rho Cd(Re) |u - v|, Cd of Schiller and Naumann. No crowding
/// correction: for dilute flows and single particles.
class SchillerNaumannDrag final : public DragLaw {
  public:
    std::string name() const override { return "SchillerNaumann"; }
    double coefficient(const DragInput& in) const override;
};

/// Di Felice (1994): K = pi/8 d^2 rho Cd eps^(2 - chi) |u - v|, Cd = (0.63 + 4.8 / sqrt(Re_s))^2,
/// Re_s = eps Re, chi = 3.7 - 0.65 exp(-(1.5 - log10 Re_s)^2 / 2).
class DiFeliceDrag final : public DragLaw {
  public:
    std::string name() const override { return "DiFelice"; }
    double coefficient(const DragInput& in) const override;
};

/// Gidaspow (1994): Ergun below eps = 0.8, Wen and Yu above; beta per unit volume of mixture,
/// K = beta V_p / (1 - eps).
class GidaspowDrag final : public DragLaw {
  public:
    std::string name() const override { return "Gidaspow"; }
    double coefficient(const DragInput& in) const override;
};

/// Koch and Hill (2001), from lattice-Boltzmann simulations of random arrays:
/// K = 3 pi mu d eps^2 (F0(phi) + F3(phi) Re_KH / 2), Re_KH = eps Re / 2, phi = 1 - eps.
class KochHillDrag final : public DragLaw {
  public:
    std::string name() const override { return "KochHill"; }
    double coefficient(const DragInput& in) const override;
};

/// Beetstra, van der Hoef and Kuipers (2007), monodisperse form:
/// K = 3 pi mu d eps F(eps, Re_s), Re_s = eps Re.
class BeetstraDrag final : public DragLaw {
  public:
    std::string name() const override { return "Beetstra"; }
    double coefficient(const DragInput& in) const override;
};

} // namespace demfoam
