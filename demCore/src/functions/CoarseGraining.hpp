// Coarse-grained continuum fields (function object `coarseGraining`; Weinhart, Thornton,
// Luding & Bokhove 2012, Granular Matter 14:289; Goldhirsch 2010; MercuryDPM's MercuryCG):
// density, solid fraction, velocity, granular temperature, size moments and the stress tensor
// on the points of a grid (a box's, or a cylinder's rings x sectors x slices: a mill's frame),
// time-averaged over the samples of each record, written for ParaView as XDMF + HDF5.
//
// With a kernel phi (CgKernel.hpp), at a point r:
//   rho = sum_i m_i phi_i,  solid fraction = sum_i V_i phi_i,  p = sum_i m_i v_i phi_i,
//   number density n = sum_i phi_i, mean diameter sum d phi / n, Sauter d32 = sum d^3 / sum d^2;
//   kinetic stress  sk = <sum_i m_i v_i v_i phi_i> - <p><p> / <rho> (the velocity fluctuations
//   about the record's mean velocity field, in time and space), granular temperature
//   T = tr(sk) / (3 <rho>);
//   contact stress  sc = sum_{pairs} f_ij (r_i - r_j) psi_ij + sum_{wall contacts} f_i (r_i - c_i)
//   psi_i, psi the kernel integrated along the branch from r_i to r_j (or to the contact point c_i
//   with a wall: Weinhart et al.'s boundary term, which keeps the stress consistent near walls) by
//   five-point Gauss-Legendre; stress = sk + sc, compression positive (a bed's vertical stress
//   is the weight above it per area).
// The point fields (rho, fractions, momentum, sizes) spread each particle whose centre is in
// the grid over the grid points near it with weights phi normalised so that they sum to one
// over the grid (sum_points phi dV = 1): the mass of the density field summed over the grid is
// the grains' mass exactly, and no particle's mass leaks out across the grid's edge (a wall).
// The stress takes the kernel as it is (its integral over space is one).
#pragma once

#include "functions/CgKernel.hpp"
#include "functions/FunctionObject.hpp"
#include "functions/SamplingGrid.hpp"
#include "sim/ContactEvents.hpp"

#include <vector>

namespace dem {

/// A record's fields, each point's values in the grid's cell order.
struct CgFields {
    std::vector<double> density, solidFraction, numberDensity, meanDiameter, sauterDiameter;
    std::vector<double> temperature;
    std::vector<double> velocity;                             ///< 3 per point
    std::vector<double> kineticStress, contactStress, stress; ///< 9 per point, row-major
    std::vector<double> volume;                               ///< each point's cell, m^3
    std::vector<Vec3> points;
    double time = 0.0, averagedOver = 0.0;
    std::size_t samples = 0;
};

class CoarseGrainingFunction final : public FunctionObject, public ContactObserver {
  public:
    CoarseGrainingFunction(const std::string& name, const Dict& d);
    void start(const Simulation& sim, const std::filesystem::path& caseDir) override;
    ContactObserver* contactObserver() override { return this; }
    /// the engine keeps the contacts' records only for the steps that are sampled
    bool wantsPairContacts() const override { return sampleNext_; }
    bool wantsWallContacts() const override { return sampleNext_; }
    void contacts(const Simulation& sim, const std::vector<ContactEvent>& events) override;
    /// the last record written (tests read it)
    const CgFields& lastRecord() const { return last_; }
    const SamplingGrid& grid() const { return grid_; }

  protected:
    void execute(const Simulation& sim) override;

  private:
    void sampleParticles(const Simulation& sim);
    void addBranch(const Vec3& from, const Vec3& to, const Vec3& force);
    void writeRecord();
    void writeIndex() const;

    SamplingGrid grid_;
    CgKernel kernel_;
    double sampleInterval_ = 0.0, timeStart_ = 0.0;

    // sums over the samples of the record
    std::vector<double> mass_, volume_, number_, d1_, d2_, d3_, momentum_, mvv_, contact_;
    std::vector<double> cellVolume_;
    std::vector<Vec3> points_;
    std::vector<int> near_;
    std::vector<double> weight_;
    std::size_t samples_ = 0;
    double lastSample_ = -1e300, recordStart_ = 0.0;
    bool sampleNext_ = true; ///< whether the coming step is one to sample

    std::filesystem::path dir_;
    std::vector<std::pair<std::string, double>> records_; ///< file, time
    CgFields last_;
};

} // namespace dem
