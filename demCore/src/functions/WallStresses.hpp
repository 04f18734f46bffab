// postProcessing/<name>/<startTime>/<wall>.xdmf (+ one <wall>_<step>.h5 per record): for every
// triangle of a mesh wall, the loads the particles put on it, averaged over the time since the
// previous record, and the energy dissipated on it since the run started - the boundary stresses
// of liners and lifters, and the impact and abrasion energies wear models take. ParaView opens
// the .xdmf as a time series of the (moving) surface with these as cell data:
//
//   normalStress  = sum dt (-F . n)           / (T A)        Pa, compressive positive
//   shearStress   = sum dt |F - (F . n) n|    / (T A)        Pa (mean magnitude)
//   traction      = sum dt F                  / (T A)        Pa, vector
//   impactPower   = sum dt P_normal           / (T A)        W/m^2
//   shearPower    = sum dt P_shear            / (T A)        W/m^2
//   impactEnergy, shearEnergy = the same sums since the start / A      J/m^2 (wear indicators)
//   contacts      = sum dt (contacts on it)   / T            mean number of contacts
//
// F: force of a contact on the wall, n: the contact normal, T: time since the last record, A: the
// triangle's area. P_normal is the rate the normal dashpot dissipates, P_shear that of the
// tangential dashpot and sliding; summed over a wall they equal the energy function's normal
// and tangential dissipation. A contact at an edge or a vertex is booked on one triangle it
// touches, so fields are smooth only over patches several contacts wide (average in ParaView
// with Cell Data to Point Data where single triangles are small).
#pragma once

#include "functions/FunctionObject.hpp"
#include "sim/ContactEvents.hpp"

#include <vector>

namespace dem {

class WallStressesFunction final : public FunctionObject, public ContactObserver {
  public:
    WallStressesFunction(const std::string& name, const Dict& d);
    void start(const Simulation& sim, const std::filesystem::path& caseDir) override;
    double bytesPerRecord() const override { return recordBytes_; }
    ContactObserver* contactObserver() override { return this; }
    bool wantsPairContacts() const override { return false; }
    /// books each wall contact of the step on its triangle
    void contacts(const Simulation& sim, const std::vector<ContactEvent>& events) override;

    /// Per-triangle fields of one wall, as last written (for tests and plots).
    struct Fields {
        std::vector<double> normalStress, shearStress, traction, impactPower, shearPower,
            impactEnergy, shearEnergy, contacts, area;
    };
    const Fields& lastRecord(std::size_t k) const { return walls_[k].last; }
    std::size_t wallIndex(std::size_t k) const { return walls_[k].wall; }

  protected:
    void execute(const Simulation& sim) override;

  private:
    struct Record {
        std::string file;
        double time;
    };
    struct Tally {
        std::size_t wall = 0, nVertices = 0;
        std::vector<double> fn, ft, f, eImpact, eShear, contacts; ///< since the last record
        std::vector<double> eImpactAll, eShearAll;                ///< since the start
        std::vector<Record> records;
        Fields last;
    };
    void writeIndex(const Tally& t, const std::string& wallName) const;

    std::vector<std::string> names_;
    std::vector<Tally> walls_;
    std::vector<int> slot_; ///< wall index -> index in walls_, or -1
    std::filesystem::path dir_;
    double timeAtRecord_ = 0.0;
    double recordBytes_ = 0.0; ///< of each record file: every wall's points, triangles, fields
};

} // namespace dem
