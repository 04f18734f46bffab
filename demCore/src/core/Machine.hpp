// Facts about the machine a run is on, for the limits checked before allocating.
#pragma once

#include <unistd.h>

namespace dem {

/// Physical memory in bytes (0 if it cannot be read).
inline double physicalMemoryBytes() {
    const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
    return pages > 0 && size > 0 ? static_cast<double>(pages) * static_cast<double>(size) : 0.0;
}

} // namespace dem
