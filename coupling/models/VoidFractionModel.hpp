// Void-fraction models for unresolved CFD-DEM: how a particle's volume goes to the cells. This is
// their part with no OpenFOAM types, tested without a mesh (tests/test_model_tables.cpp): what a
// model samples of a particle (its centre, or a lattice of points through its volume), whether
// and over what length the solid fraction is then smoothed, and the coefficients it reads for
// that. demFoam does the work: the mapping (coupling/demFoam/ParticleMapping.C) and the
// smoothing, an OpenFOAM diffusion step (VoidFractionFields.C). A model is one file, defining
// its factory, plus its row in voidFractionTable() (VoidFractionTable.cpp);
// constant/couplingProperties names it (`voidFraction divided;`).
#pragma once

#include "ModelTable.hpp"

#include <memory>
#include <string>

namespace demfoam {

/// Where a model reads its coefficients: constant/couplingProperties in demFoam (OpenFOAM's own
/// parse errors then name the file and the key), a plain map in the tests.
class ModelCoefficients {
  public:
    virtual ~ModelCoefficients() = default;
    /// The integer under key; fallback where there is none.
    virtual long integer(const std::string& key, long fallback) const = 0;
    /// The number under key, which must be there (the reader's own error otherwise).
    virtual double number(const std::string& key) const = 0;
};

class VoidFractionModel {
  public:
    virtual ~VoidFractionModel() = default;
    virtual std::string name() const = 0;
    /// Lattice points across a particle (dem::sampleLattice), each standing for an equal share
    /// of its volume: a small cube that spills across the faces of the cell it is in.
    /// kCentreOnly: the whole volume goes to the cell of the centre.
    virtual int samplesPerDiameter() const = 0;
    static constexpr int kCentreOnly = 0;
    /// L of one implicit diffusion step (1 - L^2 lap) s' = s of the mapped solid fraction, m;
    /// 0: not smoothed.
    virtual double smoothingLength() const { return 0.0; }
};

using VoidFractionFactory = std::unique_ptr<VoidFractionModel> (*)(const ModelCoefficients&);
const ModelTable<VoidFractionFactory>& voidFractionTable();
/// The model called `name`, with its coefficients read from `coefficients`; throws
/// std::invalid_argument for an unknown name (listing the known ones) or a coefficient out of
/// range (naming its key).
std::unique_ptr<VoidFractionModel> makeVoidFractionModel(const std::string& name,
                                                         const ModelCoefficients& coefficients);

} // namespace demfoam
