#include "functions/DissipationField.hpp"

#include "io/Hdf5File.hpp"

#include <cstdio>

namespace dem {

DissipationField::DissipationField(SamplingGrid grid) : grid_(std::move(grid)) {
    const auto n = static_cast<std::size_t>(grid_.cellCount());
    for (auto* v : {&normal_, &shear_, &other_, &contacts_, &written_})
        v->assign(n, 0.0);
    for (int c = 0; c < grid_.cellCount(); ++c) {
        centres_.push_back(grid_.cellCentre(c));
        volume_.push_back(grid_.cellVolume(c));
    }
}

void DissipationField::add(const std::vector<ContactEvent>& events, double dt) {
    for (const ContactEvent& e : events) {
        const int c = grid_.cellOf(e.point);
        if (c < 0) continue;
        const auto k = static_cast<std::size_t>(c);
        normal_[k] += e.normalDampingEnergy(dt);
        shear_[k] += e.tangentialDampingEnergy(dt) + e.frictionEnergy(dt);
        other_[k] += e.rollingEnergy(dt);
        contacts_[k] += 1.0;
    }
}

void DissipationField::write(const std::filesystem::path& dir, const std::string& name, double time,
                             double span) {
    const auto n = static_cast<std::size_t>(grid_.cellCount());
    std::vector<double> total(n), normal(n), shear(n), contacts(n);
    const double per = span > 0.0 ? 1.0 / span : 0.0;
    for (std::size_t c = 0; c < n; ++c) {
        const double f = per / volume_[c];
        normal[c] = normal_[c] * f;
        shear[c] = shear_[c] * f;
        total[c] = (normal_[c] + shear_[c] + other_[c]) * f;
        contacts[c] = contacts_[c] * f;
        written_[c] += normal_[c] + shear_[c] + other_[c];
    }
    char stepName[40];
    std::snprintf(stepName, sizeof stepName, "_field_%06zu.h5", records_.size());
    const std::string file = name + stepName;
    Hdf5Output h5(dir / file);
    h5.write("points", centres_);
    h5.write("dissipationPower", total.data(), n);
    h5.write("normalPower", normal.data(), n);
    h5.write("shearPower", shear.data(), n);
    h5.write("contacts", contacts.data(), n);
    h5.write("cellVolume", volume_.data(), n);
    h5.attribute("time", time);
    h5.attribute("averagedOver", span);
    h5.commit();

    const std::string dims = xdmfDimensions(grid_.divisions());
    std::string g = xdmfStructuredGrid(file, dims);
    for (const char* f :
         {"dissipationPower", "normalPower", "shearPower", "contacts", "cellVolume"})
        g += xdmfAttribute(file, f, {f, dims, 1}, "Node");
    records_.push_back({file, time, g});
    writeXdmfIndex(dir / (name + "_field.xdmf"), name, records_);
    for (auto* v : {&normal_, &shear_, &other_, &contacts_})
        std::fill(v->begin(), v->end(), 0.0);
}

} // namespace dem
