#include "case/ParticleBudget.hpp"

#include "core/Machine.hpp"
#include "core/Types.hpp"
#include "io/Dict.hpp"
#include "io/DictKeys.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>

namespace dem {

double ParticleBudget::physicalMemory() {
    return physicalMemoryBytes();
}

namespace {

/// One budget: its cap, the memory an item takes, and the variable that lowers it.
struct Budget {
    double cap, bytesEach;
    const char* variable;
    const char* items;   ///< "particles", "triangles"
    const char* perItem; ///< the memory an item takes, as the message says it
};
constexpr Budget kParticles{ParticleBudget::kCap, ParticleBudget::kBytesPerParticle,
                            "DEM_MAX_PARTICLES", "particles", "1 KiB a particle"};
constexpr Budget kTriangles{TriangleBudget::kCap, TriangleBudget::kBytesPerTriangle,
                            "DEM_MAX_TRIANGLES", "triangles", "512 B a triangle"};

/// The smaller of the cap, memory at bytesEach an item, and the environment's variable.
double limitOf(const Budget& b) {
    const double memory = physicalMemoryBytes();
    double most = memory > 0 ? std::min(b.cap, memory / b.bytesEach) : b.cap;
    if (const char* env = std::getenv(b.variable)) {
        char* end = nullptr;
        const double user = std::strtod(env, &end);
        if (end != env && *end == '\0' && user >= 0) most = std::min(most, user);
    }
    return most;
}

/// Fails d's `key` if n items are more than the budget allows, naming the limit and why;
/// `prefix` comes before it ("at most", "a wall of at most"), `what` before n.
void checkAgainst(const Budget& b, const Dict& d, const std::string& key, double n,
                  const std::string& prefix, const std::string& what) {
    const double most = limitOf(b);
    if (n <= most) return; // a NaN fails too
    d.fail(key, prefix + " " + shortNumber(most) + " " + b.items + " (the cap " +
                    shortNumber(b.cap) + ", and this machine's " +
                    shortNumber(physicalMemoryBytes() / 1073741824.0) + " GiB at about " +
                    b.perItem + (std::getenv(b.variable) ? std::string(", ") + b.variable : "") +
                    ")" + (what.empty() ? std::string() : "; " + what + " " + shortNumber(n)));
}

} // namespace

double ParticleBudget::limit() {
    return limitOf(kParticles);
}

double TriangleBudget::limit() {
    return limitOf(kTriangles);
}

void TriangleBudget::check(const Dict& d, const std::string& key, double n,
                           const std::string& what) {
    checkAgainst(kTriangles, d, key, n, "a wall of at most", what);
}

double ParticleBudget::meanVolume(const SizeDistribution& sizes) {
    std::mt19937_64 rng(12345); // fixed: the check gives the same answer every time
    double sum = 0;
    constexpr int kDraws = 4096;
    for (int k = 0; k < kDraws; ++k) {
        const double d = sizes.sample(rng);
        sum += d * d * d;
    }
    return kPi / 6.0 * sum / kDraws;
}

void ParticleBudget::check(const Dict& d, const std::string& key, double n,
                           const std::string& what) {
    checkAgainst(kParticles, d, key, n, "at most", what);
}

} // namespace dem
