#include "case/ParticleBudget.hpp"

#include "core/Types.hpp"
#include "io/Dict.hpp"
#include "io/DictKeys.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>

namespace dem {

double ParticleBudget::physicalMemory() {
    const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
    return pages > 0 && size > 0 ? static_cast<double>(pages) * static_cast<double>(size) : 0.0;
}

double ParticleBudget::limit() {
    const double memory = physicalMemory();
    double most = memory > 0 ? std::min(kCap, memory / kBytesPerParticle) : kCap;
    if (const char* env = std::getenv("DEM_MAX_PARTICLES")) {
        char* end = nullptr;
        const double user = std::strtod(env, &end);
        if (end != env && *end == '\0' && user >= 0) most = std::min(most, user);
    }
    return most;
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
