// Energies sorted into logarithmic bins, the form of Cleary's collision energy spectra: how many
// collisions (and how much energy) fell in each bin, and how many had at least a given energy.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace dem {

class EnergySpectrum {
  public:
    /// Bins from eMin up to at least eMax (J), binsPerDecade to a factor of ten; bin k holds
    /// energies in [lowerEdge(k), lowerEdge(k + 1)).
    EnergySpectrum(double eMin, double eMax, int binsPerDecade)
        : eMin_(eMin), perDecade_(binsPerDecade) {
        if (!(eMin > 0.0) || !(eMax > eMin) || binsPerDecade < 1)
            throw std::invalid_argument(
                "EnergySpectrum: needs 0 < eMin < eMax and binsPerDecade >= 1");
        const double decades = std::log10(eMax / eMin);
        bins_ = static_cast<std::size_t>(std::ceil(decades * perDecade_ - 1e-9));
        if (bins_ == 0) bins_ = 1;
        count_.assign(bins_, 0);
        energy_.assign(bins_, 0.0);
    }

    std::size_t bins() const { return bins_; }
    double lowerEdge(std::size_t k) const {
        return eMin_ * std::pow(10.0, static_cast<double>(k) / perDecade_);
    }

    /// Books one energy. Below eMin (zero, or round-off below it) it counts under `below`, at or
    /// above the top edge under `above`: every energy is in total().
    void add(double e) {
        ++total_;
        sum_ += e;
        if (!(e >= eMin_)) { // NaN too
            ++below_;
            return;
        }
        auto k = static_cast<std::size_t>(std::floor(std::log10(e / eMin_) * perDecade_));
        // the edges as lowerEdge computes them decide, not the logarithm's round-off
        while (k > 0 && e < lowerEdge(k))
            --k;
        while (k < bins_ && e >= lowerEdge(k + 1))
            ++k;
        if (k >= bins_) {
            ++above_;
            aboveEnergy_ += e;
            return;
        }
        ++count_[k];
        energy_[k] += e;
    }

    std::uint64_t count(std::size_t k) const { return count_[k]; }
    /// the energies of bin k summed, J
    double energy(std::size_t k) const { return energy_[k]; }
    std::uint64_t below() const { return below_; }
    std::uint64_t above() const { return above_; }
    std::uint64_t total() const { return total_; }
    double sum() const { return sum_; }

    /// How many had at least lowerEdge(k) (bins k and up, and those above the top).
    std::uint64_t countAtLeast(std::size_t k) const {
        std::uint64_t n = above_;
        for (std::size_t q = k; q < bins_; ++q)
            n += count_[q];
        return n;
    }

  private:
    double eMin_;
    int perDecade_;
    std::size_t bins_ = 0;
    std::vector<std::uint64_t> count_;
    std::vector<double> energy_;
    std::uint64_t below_ = 0, above_ = 0, total_ = 0;
    double sum_ = 0.0, aboveEnergy_ = 0.0;
};

} // namespace dem
