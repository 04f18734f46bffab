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

/// The smaller of `cap`, memory at `bytesEach` an item, and the environment's `variable`.
double budget(double cap, double bytesEach, const char* variable) {
    const double memory = ParticleBudget::physicalMemory();
    double most = memory > 0 ? std::min(cap, memory / bytesEach) : cap;
    if (const char* env = std::getenv(variable)) {
        char* end = nullptr;
        const double user = std::strtod(env, &end);
        if (end != env && *end == '\0' && user >= 0) most = std::min(most, user);
    }
    return most;
}

} // namespace

double ParticleBudget::limit() {
    return budget(kCap, kBytesPerParticle, "DEM_MAX_PARTICLES");
}

double TriangleBudget::limit() {
    return budget(kCap, kBytesPerTriangle, "DEM_MAX_TRIANGLES");
}

void TriangleBudget::check(const Dict& d, const std::string& key, double n,
                           const std::string& what) {
    const double most = limit();
    if (!(n <= most))
        d.fail(key, "a wall of at most " + shortNumber(most) + " triangles (the cap " +
                        shortNumber(kCap) + ", and this machine's " +
                        shortNumber(ParticleBudget::physicalMemory() / 1073741824.0) +
                        " GiB at about 512 B a triangle" +
                        (std::getenv("DEM_MAX_TRIANGLES") ? ", DEM_MAX_TRIANGLES" : "") + "); " +
                        what + " " + shortNumber(n));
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

bool ParticleBudget::limitFromEnvironment() {
    return std::getenv("DEM_MAX_PARTICLES") != nullptr;
}

void ParticleBudget::check(const Dict& d, const std::string& key, double n,
                           const std::string& what) {
    const double most = limit();
    if (!(n <= most)) // a NaN fails too
        d.fail(key, "at most " + shortNumber(most) + " particles (the cap " + shortNumber(kCap) +
                        ", and this machine's " + shortNumber(physicalMemory() / 1073741824.0) +
                        " GiB at about 1 KiB a particle" +
                        (limitFromEnvironment() ? ", DEM_MAX_PARTICLES" : "") + ")" +
                        (what.empty() ? std::string() : "; " + what + " " + shortNumber(n)));
}

} // namespace dem
