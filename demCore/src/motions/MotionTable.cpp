// The one place that lists the wall motions: add a row here for a new one.
#include "motions/MotionTable.hpp"

#include "io/TableChoice.hpp"

namespace dem {

Motion readStaticMotion(const MotionInput& in);
Motion readRotationMotion(const MotionInput& in);
Motion readVibrationMotion(const MotionInput& in);
Motion readTranslationMotion(const MotionInput& in);
Motion readTableMotion(const MotionInput& in);
Motion readRockingMotion(const MotionInput& in);

const std::vector<MotionType>& motionTable() {
    static const std::vector<MotionType> table = {
        {"static", &readStaticMotion, true},
        {"rotation", &readRotationMotion, true},
        {"vibration", &readVibrationMotion, false},
        {"translation", &readTranslationMotion, false},
        {"table", &readTableMotion, false},
        {"rocking", &readRockingMotion, false},
    };
    return table;
}

Motion readWallMotion(const MotionInput& in) {
    if (!in.dict.has("motion")) return Motion{};
    const Dict d = in.dict.sub("motion");
    const MotionType& t = chooseRow(d, "type", motionTable(), [&](const MotionType& row) {
        return !in.ownAxisOnly || row.aboutOwnAxis;
    });
    const Motion m = t.read(MotionInput{d, in.origin, in.axis, in.drumRadius, in.meanRadius,
                                        in.gravity, in.ownAxisOnly, in.caseDir});
    d.rejectUnknown();
    return m;
}

} // namespace dem
