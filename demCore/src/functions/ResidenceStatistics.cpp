#include "functions/ResidenceStatistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem {

double closedVesselVariance(double pe) {
    if (pe < 1e-4) return 1.0 - pe / 3.0; // the series, where the closed form cancels
    return 2.0 / pe - 2.0 / (pe * pe) * (1.0 - std::exp(-pe));
}

double closedVesselPeclet(double s2) {
    if (s2 >= 1.0) return 0.0;
    if (s2 <= 0.0) return std::numeric_limits<double>::infinity();
    // the variance falls monotonically with Pe: bisect in log Pe
    double lo = std::log(1e-8), hi = std::log(1e12);
    for (int it = 0; it < 200 && hi - lo > 1e-13; ++it) {
        const double mid = 0.5 * (lo + hi);
        (closedVesselVariance(std::exp(mid)) > s2 ? lo : hi) = mid;
    }
    return std::exp(0.5 * (lo + hi));
}

ResidenceStatistics residenceStatistics(const std::vector<double>& times) {
    ResidenceStatistics s;
    s.count = times.size();
    if (times.empty()) return s;
    double sum = 0.0;
    for (double t : times)
        sum += t;
    s.mean = sum / static_cast<double>(times.size());
    double sq = 0.0;
    for (double t : times)
        sq += (t - s.mean) * (t - s.mean);
    s.variance = sq / static_cast<double>(times.size());
    s.sigma2Theta = s.mean > 0.0 ? s.variance / (s.mean * s.mean) : 0.0;
    s.peclet = closedVesselPeclet(s.sigma2Theta);
    const auto [lo, hi] = std::minmax_element(times.begin(), times.end());
    s.shortest = *lo;
    s.longest = *hi;
    return s;
}

ResidenceHistogram residenceHistogram(const std::vector<double>& times, int bins) {
    ResidenceHistogram h;
    if (times.empty() || bins < 1) return h;
    const double top = *std::max_element(times.begin(), times.end());
    const double width = top > 0.0 ? top * (1.0 + 1e-12) / bins : 1.0;
    std::vector<double> n(static_cast<std::size_t>(bins), 0.0);
    for (double t : times)
        n[std::min(static_cast<std::size_t>(t / width), n.size() - 1)] += 1.0;
    const double total = static_cast<double>(times.size());
    double cumulative = 0.0;
    for (int b = 0; b < bins; ++b) {
        cumulative += n[static_cast<std::size_t>(b)];
        h.middle.push_back((b + 0.5) * width);
        h.e.push_back(n[static_cast<std::size_t>(b)] / (total * width));
        h.f.push_back(cumulative / total);
    }
    return h;
}

} // namespace dem
