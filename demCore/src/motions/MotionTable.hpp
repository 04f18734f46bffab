// The run-time selection table of wall motions: the 'type' of a wall's 'motion' block ->
// the reader that builds its Motion (walls/Motion.hpp). A new motion is one new file under
// motions/ (its MotionLaw and its reader) plus one row in MotionTable.cpp.
#pragma once

#include "core/Types.hpp"
#include "walls/Motion.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace dem {

class Dict;

/// What a motion's reader gets: its block of the case file and what the wall it moves knows.
struct MotionInput {
    const Dict& dict;   ///< the wall's 'motion' block
    Vec3 origin;        ///< the wall's own reference point (a drum's centre, a plane's point)
    Vec3 axis;          ///< the wall's own axis (a drum's), unit
    double drumRadius;  ///< > 0: the wall is a drum of this radius (it has a critical speed)
    double meanRadius;  ///< mean radius of the particles present (for the critical speed)
    Vec3 gravity;       ///< m/s^2
    bool ownAxisOnly;   ///< the wall may only turn about its own axis (a cylinder)
    std::filesystem::path caseDir;
};

using MotionReader = Motion (*)(const MotionInput&);

struct MotionType {
    const char* name;
    MotionReader read;
    /// a turn about the wall's own axis, which leaves a cylinder's shape in place: the only
    /// motions a cylinder wall takes
    bool aboutOwnAxis;
};

/// The registry, in the order the error messages list it.
const std::vector<MotionType>& motionTable();

/// The motion of a wall: its 'motion' block read through the table (static without one);
/// an unknown type lists the valid ones. `in.dict` is the wall's block.
Motion readWallMotion(const MotionInput& in);

} // namespace dem
