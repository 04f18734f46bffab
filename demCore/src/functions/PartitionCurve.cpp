#include "functions/PartitionCurve.hpp"

#include <unsupported/Eigen/NonLinearOptimization>

#include <cmath>
#include <limits>

namespace dem {

double PartitionCurve::sizeAt(double fraction) const {
    double dPrev = 0.0, pPrev = -1.0;
    for (std::size_t k = 0; k < size.size(); ++k) {
        const double p = partition(k);
        if (p < 0.0) continue;
        if (p >= fraction) {
            // the curve starts above it: the size lies below the classes' range
            if (pPrev < 0.0) return std::numeric_limits<double>::quiet_NaN();
            if (p == pPrev) return size[k];
            return dPrev + (size[k] - dPrev) * (fraction - pPrev) / (p - pPrev);
        }
        dPrev = size[k], pPrev = p;
    }
    return std::numeric_limits<double>::quiet_NaN();
}

double WhitenCurve::partition(double d) const {
    const double x = d / d50c;
    // e^(alpha x) overflows for sharp curves far above the cut, where the curve is 1
    if (alpha * x > 700.0) return 1.0;
    return 1.0 - c * (std::exp(alpha) - 1.0) / (std::exp(alpha * x) + std::exp(alpha) - 2.0);
}

namespace {
/// The weighted misfit of Whiten's curve, for Eigen's Levenberg-Marquardt: parameters
/// (log alpha, log d50c, c)
struct WhitenMisfit {
    using Scalar = double;
    enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
    using InputType = Eigen::VectorXd;
    using ValueType = Eigen::VectorXd;
    using JacobianType = Eigen::MatrixXd;
    std::vector<double> d, p, w;
    int inputs() const { return 3; }
    int values() const { return static_cast<int>(d.size()); }
    int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
        WhitenCurve c;
        c.alpha = std::exp(x[0]), c.d50c = std::exp(x[1]), c.c = x[2];
        for (std::size_t k = 0; k < d.size(); ++k)
            f[static_cast<Eigen::Index>(k)] = w[k] * (c.partition(d[k]) - p[k]);
        return 0;
    }
};
} // namespace

WhitenCurve fitWhiten(const PartitionCurve& pc) {
    WhitenMisfit m;
    double total = 0.0;
    for (std::size_t k = 0; k < pc.size.size(); ++k)
        if (pc.partition(k) >= 0.0) total += pc.over[k] + pc.under[k];
    for (std::size_t k = 0; k < pc.size.size(); ++k) {
        const double p = pc.partition(k);
        if (p < 0.0) continue;
        m.d.push_back(pc.size[k]);
        m.p.push_back(p);
        m.w.push_back(std::sqrt((pc.over[k] + pc.under[k]) / total));
    }
    WhitenCurve out;
    if (m.d.size() < 3) return out;
    // start from the curve's own cut, a moderate sharpness, and its finest class's bypass
    double d50 = pc.sizeAt(0.5);
    if (!std::isfinite(d50)) d50 = m.d[m.d.size() / 2];
    Eigen::VectorXd x(3);
    x << std::log(3.0), std::log(d50), 1.0 - m.p.front();
    Eigen::Index evaluations = 0;
    const auto status = Eigen::LevenbergMarquardt<WhitenMisfit>::lmdif1(m, x, &evaluations, 1e-12);
    out.alpha = std::exp(x[0]), out.d50c = std::exp(x[1]), out.c = x[2];
    Eigen::VectorXd f(m.values());
    m(x, f);
    out.rms = std::sqrt(f.squaredNorm());
    out.fitted = status >= 1 && status <= 4 && std::isfinite(out.rms);
    return out;
}

} // namespace dem
