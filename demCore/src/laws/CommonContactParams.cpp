#include "laws/CommonContactParams.hpp"

#include "io/Dict.hpp"

namespace dem {

CommonContactParams readCommonContactParams(const Dict& d) {
    CommonContactParams p;
    if (d.has("restitution")) {
        const double e = d.getDouble("restitution");
        if (!(e > 0.0 && e <= 1.0)) d.fail("restitution", "a coefficient of restitution in (0, 1]");
        p.restitution = e;
    } else {
        d.fail("restitution", "a coefficient of restitution in (0, 1] (it is missing)");
    }
    p.friction = d.getNonNegative("friction", 0.5);
    p.rollingFriction = d.getNonNegative("rollingFriction", 0.0);
    p.capSpringOnly =
        d.getChoice("tangentialCap", {"total", "springOnly"}, "total") == "springOnly";
    return p;
}

} // namespace dem
