// 'static': the wall stays where it is (torques on it are taken about its own reference point).
#include "motions/MotionTable.hpp"

namespace dem {

Motion readStaticMotion(const MotionInput& in) {
    Motion m;
    m.origin = in.origin;
    return m;
}

} // namespace dem
