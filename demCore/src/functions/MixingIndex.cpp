#include "functions/MixingIndex.hpp"

#include <cmath>

namespace dem {

MixingIndex mixingIndex(const std::vector<double>& count, const std::vector<double>& tracer,
                        double minCount) {
    MixingIndex r;
    double n = 0.0, tr = 0.0;
    for (std::size_t c = 0; c < count.size(); ++c)
        if (count[c] >= minCount && count[c] > 0.0) {
            ++r.cells;
            n += count[c];
            tr += tracer[c];
        }
    if (r.cells == 0) return r;
    r.particles = n;
    r.fraction = tr / n;
    double s2 = 0.0;
    for (std::size_t c = 0; c < count.size(); ++c)
        if (count[c] >= minCount && count[c] > 0.0) {
            const double x = tracer[c] / count[c] - r.fraction;
            s2 += count[c] * x * x;
        }
    r.variance = s2 / n;
    r.segregated = r.fraction * (1.0 - r.fraction);
    r.random = r.segregated * static_cast<double>(r.cells) / n;
    if (r.segregated > 0.0) {
        r.intensity = r.variance / r.segregated;
        r.lacey =
            r.segregated > r.random ? (r.segregated - r.variance) / (r.segregated - r.random) : 1.0;
    }
    return r;
}

MixingRate fitMixingRate(const std::vector<double>& t, const std::vector<double>& m, double mMax) {
    double s = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    MixingRate r;
    for (std::size_t k = 0; k < t.size() && k < m.size(); ++k) {
        if (!(m[k] < mMax)) continue;
        const double y = std::log(1.0 - m[k]);
        s += 1, sx += t[k], sy += y, sxx += t[k] * t[k], sxy += t[k] * y;
        ++r.points;
    }
    const double det = s * sxx - sx * sx;
    if (r.points < 2 || !(det > 0.0)) return r;
    const double slope = (s * sxy - sx * sy) / det;
    const double intercept = (sy - slope * sx) / s;
    r.rate = -slope;
    r.m0 = 1.0 - std::exp(intercept);
    return r;
}

} // namespace dem
