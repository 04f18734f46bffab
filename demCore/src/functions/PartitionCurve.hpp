// A screen's (or a classifier's) partition curve: the fraction of the feed of each size that
// reports to the oversize, from the mass each size class sent to the oversize and to the
// undersize outlets (Wills' Mineral Processing Technology, ch. 8-9; Napier-Munn et al. 1996,
// ch. 9).
//   d50   the size with partition 0.5 (the cut size), d25 and d75 likewise;
//   Ep    the probable error (d75 - d25) / 2 (Ecart probable), and the imperfection Ep / d50;
//   Whiten's curve, the fraction to the oversize
//     P(d) = 1 - C (e^alpha - 1) / (e^(alpha x) + e^alpha - 2),   x = d / d50c,
//   with sharpness alpha, corrected cut d50c, and 1 - C the fines that bypass to the oversize,
//   fitted by least squares weighted by each class's feed mass (Eigen's Levenberg-Marquardt).
// Sizes are read off the curve by linear interpolation between the classes' representative
// diameters, at the first crossing from below.
#pragma once

#include <vector>

namespace dem {

struct PartitionCurve {
    std::vector<double> size;        ///< each class's representative diameter, m (ascending)
    std::vector<double> over, under; ///< mass of the class in each product, kg
    /// over / (over + under), or -1 for a class with no feed
    double partition(std::size_t k) const {
        const double feed = over[k] + under[k];
        return feed > 0.0 ? over[k] / feed : -1.0;
    }
    /// the size where the curve first reaches `fraction`; NaN where it never does, or where
    /// its first class with feed is already there (the size is below the classes' range)
    double sizeAt(double fraction) const;
};

struct WhitenCurve {
    double alpha = 0.0, d50c = 0.0, c = 1.0;
    double rms = 0.0;    ///< feed-weighted rms misfit of the partition
    bool fitted = false; ///< false: too few classes with feed, or no convergence
    double partition(double d) const;
};

/// Whiten's curve through the classes with feed (at least three are needed).
WhitenCurve fitWhiten(const PartitionCurve& p);

} // namespace dem
