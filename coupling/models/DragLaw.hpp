// Drag laws for unresolved CFD-DEM: the momentum exchange coefficient K of one particle, so that
// the fluid pushes it with F = K (u - v) (u: fluid velocity at the particle, v: its velocity).
// Plain C++ with no OpenFOAM types, so each law is tested against its formula without a mesh
// (tests/test_drag_laws.cpp). A law is one file, its class and the factory that makes it
// (makeDiFeliceDrag()), plus its row in dragLawTable() (DragLawTable.cpp);
// constant/couplingProperties names it (`drag DiFelice;`).
//
// Conventions: Re = rho |u - v| d / mu (particle Reynolds number on the slip speed; some laws
// use eps Re, the superficial one); eps is the fluid volume fraction at the particle; d its
// volume-equivalent diameter. Laws for dense suspensions are written, as in the two-fluid
// literature, for a momentum equation with -eps grad p (Zhou et al.'s set II, "model A"): with
// the pressure gradient force -V grad p on the particle, a fixed bed's pressure drop follows.
#pragma once

#include "ModelTable.hpp"

#include <memory>
#include <string>

namespace demfoam {

struct DragInput {
    double voidFraction = 1.0; ///< eps, fluid volume fraction at the particle (0, 1]
    double diameter = 0.0;     ///< d, volume-equivalent diameter, m
    double slip = 0.0;         ///< |u - v|, m/s
    double rho = 0.0;          ///< fluid density, kg/m^3
    double mu = 0.0;           ///< fluid dynamic viscosity, Pa s
};

class DragLaw {
  public:
    virtual ~DragLaw() = default;
    virtual std::string name() const = 0;
    /// K >= 0, N s/m.
    virtual double coefficient(const DragInput& in) const = 0;
};

/// Standard drag coefficient of an isolated sphere (Schiller and Naumann 1933): 24/Re
/// (1 + 0.15 Re^0.687) up to Re = 1000, 0.44 above; Re > 0.
double schillerNaumannCd(double Re);

/// Stokes' K = 3 pi mu d, the small-Re limit every law meets for a lone particle.
double stokesCoefficient(const DragInput& in);

using DragLawFactory = std::unique_ptr<DragLaw> (*)();
const ModelTable<DragLawFactory>& dragLawTable();
/// The law called `name`; throws std::invalid_argument listing the known names otherwise.
std::unique_ptr<DragLaw> makeDragLaw(const std::string& name);

} // namespace demfoam
