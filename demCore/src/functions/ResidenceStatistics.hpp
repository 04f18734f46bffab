// Statistics of a residence time distribution (Levenspiel, Chemical Reaction Engineering, ch.
// 13-15): mean, variance, the dimensionless variance sigma_theta^2 = variance / mean^2, and
// the axial dispersion the variance implies for a closed vessel, through
//   sigma_theta^2 = 2/Pe - 2/Pe^2 (1 - exp(-Pe)),   Pe = u L / D,
// which runs from 1 (Pe -> 0, a mixed tank) to 0 (Pe -> infinity, plug flow).
#pragma once

#include <vector>

namespace dem {

/// sigma_theta^2 of a closed vessel with Peclet number pe > 0.
double closedVesselVariance(double pe);
/// The Peclet number of a closed vessel whose dimensionless variance is s2 (inverse of the
/// above): 0 for s2 >= 1, +infinity for s2 <= 0.
double closedVesselPeclet(double s2);

struct ResidenceStatistics {
    std::size_t count = 0;
    double mean = 0.0, variance = 0.0; ///< s, s^2
    double sigma2Theta = 0.0;          ///< variance / mean^2
    double peclet = 0.0;               ///< closed vessel; dispersion number D/(u L) = 1/Pe
    double shortest = 0.0, longest = 0.0;
};

ResidenceStatistics residenceStatistics(const std::vector<double>& times);

/// The distribution as a histogram of `bins` over [0, longest]: each bin's middle, E (1/s,
/// integrating to 1) and F (the fraction out by the bin's end).
struct ResidenceHistogram {
    std::vector<double> middle, e, f;
};
ResidenceHistogram residenceHistogram(const std::vector<double>& times, int bins);

} // namespace dem
