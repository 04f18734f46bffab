// Where a charge dissipates its energy: the power per unit volume each cell of a grid takes,
// from the energy every contact dissipates in a step, booked at its contact point (the spatial
// part of collisionSpectra, Cleary 2009: the toe of a mill's charge, the impact zone under a
// stream). Written as records of a structured grid for ParaView: <name>_field_NNNNNN.h5 indexed
// by <name>_field.xdmf, with point fields (at the cells' centres) dissipationPower,
// normalPower, shearPower (W/m^3, each the mean over the time since the previous record) and
// contacts (contact-steps per second per m^3), and cellVolume.
#pragma once

#include "functions/SamplingGrid.hpp"
#include "io/XdmfIndex.hpp"
#include "sim/ContactEvents.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace dem {

class DissipationField {
  public:
    explicit DissipationField(SamplingGrid grid);
    /// Books the step's contacts (length dt) at their points.
    void add(const std::vector<ContactEvent>& events, double dt);
    /// Writes the record of the time since the last one (span s) under dir, named after
    /// `name`, and starts a new one.
    void write(const std::filesystem::path& dir, const std::string& name, double time, double span);
    /// The energy cell c has taken since the start, over the records written (J).
    double energyWritten(int c) const { return written_[static_cast<std::size_t>(c)]; }
    const SamplingGrid& grid() const { return grid_; }

  private:
    SamplingGrid grid_;
    std::vector<double> normal_, shear_, other_, contacts_; ///< J (and counts) this record
    std::vector<double> written_;                           ///< J per cell, in the records so far
    std::vector<Vec3> centres_;  ///< of the cells (the grid does not change)
    std::vector<double> volume_; ///< of the cells, m^3
    std::vector<XdmfGrid> records_;
};

} // namespace dem
