// The keys every contact law reads alike from its interaction block: restitution, friction,
// rollingFriction, tangentialCap (CommonContactParams, contact/ContactLaw.hpp).
#pragma once

#include "contact/ContactLaw.hpp"

namespace dem {

class Dict;

/// Reads and checks restitution (required, in (0, 1]), friction and rollingFriction (>= 0),
/// and tangentialCap (total | springOnly, default total).
CommonContactParams readCommonContactParams(const Dict& d);

} // namespace dem
