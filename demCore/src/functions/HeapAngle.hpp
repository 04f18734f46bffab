// Angle of repose and packing of a heap (function object `heapAngle`).
//
// The heap's top surface is sampled in bins along a horizontal axis: a bin's height is the
// highest particle top in it (the true top of a superquadric, from its support function), above
// the lowest particle bottom (the floor). Each flank's angle is the least-squares slope of the
// bin heights between two fractions of the heap height (default 20 % and 80 %), walked outward
// from the peak; the angle of repose is the mean of the two. The packing fraction is measured
// inside the heap, away from its surface and the floor: in the bins higher than half the heap,
// between one mean grain diameter above the floor and one below the bin's top, it is the volume
// of the grains whose centres lie there over the volume there (bin width x depth x height), an
// estimator without bias for a uniform packing. Vertical is +z.
#pragma once

#include "core/Types.hpp"
#include "functions/FunctionObject.hpp"

#include <vector>

namespace dem {

class ParticleStore;

/// One particle as the heap measurement sees it.
struct HeapGrain {
    double along;  ///< coordinate along the measuring axis
    double bottom; ///< lowest and highest z of the particle
    double top;
    double centre; ///< z of the centre
    double volume;
};

struct HeapSettings {
    double binWidth = 0.0; ///< m
    double fitLow = 0.2;   ///< fractions of the heap height between which flanks are fitted
    double fitHigh = 0.8;
};

struct HeapProfile {
    double height = 0.0;                      ///< peak above the floor, m
    double angleLeft = 0.0, angleRight = 0.0; ///< flank angles, degrees (0 if too few bins)
    double angle = 0.0;                       ///< mean of the flanks that could be fitted, degrees
    double packing = 0.0;                     ///< solid fraction inside the heap's upper half
    int binsLeft = 0, binsRight = 0;          ///< bins in each flank's fit
};

/// The measurement itself, on plain values (tested directly).
/// depth: the heap's extent across the axis (a slot's width), m.
HeapProfile measureHeap(const std::vector<HeapGrain>& grains, const HeapSettings& s, double depth);

/// The store's particles as heap grains along horizontal axis 0 (x) or 1 (y); `depth` gets the
/// extent across it.
std::vector<HeapGrain> heapGrains(const ParticleStore& p, int axis, double* depth);

class HeapAngleFunction final : public FunctionObject {
  public:
    HeapAngleFunction(const std::string& name, const Dict& d);
    void start(const Simulation& sim, const std::filesystem::path& caseDir) override;

  protected:
    void execute(const Simulation& sim) override;

  private:
    int axis_ = 0;
    HeapSettings settings_;
    double depth_ = 0.0; ///< as given; 0: the grains' extent across the axis
    std::ofstream out_;
};

} // namespace dem
