// The keys every contact law reads alike from its interaction block: restitution, friction,
// rollingFriction (CommonContactParams, contact/ContactLaw.hpp).
#pragma once

#include "contact/ContactLaw.hpp"

namespace dem {

class Dict;

/// Reads and checks restitution (required, in (0, 1]), friction and rollingFriction (>= 0).
CommonContactParams readCommonContactParams(const Dict& d);

} // namespace dem
