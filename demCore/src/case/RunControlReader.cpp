// 'time', 'output' and 'functions': the time step (from the laws' binary collision time unless
// given), the output intervals, and the function objects (functions/FunctionObjectTable.hpp).
#include "case/CaseReaders.hpp"

#include "functions/FunctionObjectTable.hpp"
#include "io/Dict.hpp"
#include "io/DictKeys.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

void readTimeAndOutput(const Dict& root, Case& c) {
    Simulation& sim = c.sim;
    RunControl& rc = c.control;
    const Dict t = root.sub("time");
    rc.endTime = t.getPositive("endTime");
    rc.stepsPerCollision = t.getDouble("stepsPerCollision", 20.0);
    if (!(rc.stepsPerCollision >= 5.0))
        t.fail("stepsPerCollision", "at least 5 steps per collision (fewer is unstable or wrong)");
    rc.impactVelocity = t.getPositive("impactVelocity", 1.0);
    rc.collisionTime = sim.minCollisionTime(rc.impactVelocity);
    if (t.has("timeStep")) {
        sim.dt = t.getPositive("timeStep");
        rc.userTimeStep = true;
        if (std::isfinite(rc.collisionTime) && sim.dt > rc.collisionTime / 5.0)
            t.fail("timeStep",
                   "at most t_c/5 = " + shortNumber(rc.collisionTime / 5.0) +
                       " s (binary collision time t_c = " + shortNumber(rc.collisionTime) +
                       " s); a larger step is unstable or inaccurate");
    } else {
        if (!std::isfinite(rc.collisionTime))
            t.fail("timeStep", "a time step (there are no contacts to derive one from)");
        sim.dt = rc.collisionTime / rc.stepsPerCollision;
    }
    t.rejectUnknown();

    const Dict out = root.subOrEmpty("output");
    const Dict outP = out.subOrEmpty("particles"), outR = out.subOrEmpty("restart"),
               outL = out.subOrEmpty("log");
    rc.particlesInterval = outP.getNonNegative("interval", rc.endTime / 20);
    if (outP.has("fields")) {
        std::string names;
        for (const auto& fc : snapshotFields())
            names += (names.empty() ? "" : ", ") + fc.first;
        rc.snapshots.fields = outP.getStringList("fields");
        for (const std::string& f : rc.snapshots.fields) {
            const auto& all = snapshotFields();
            if (std::none_of(all.begin(), all.end(), [&](const auto& fc) { return fc.first == f; }))
                outP.fail("fields", "a list of snapshot fields, each one of: " + names + " (got '" +
                                        f + "')");
        }
        if (rc.snapshots.fields.empty())
            outP.fail("fields", "at least one field (position and radius are always written)");
    }
    rc.snapshots.single = outP.getChoice("precision", {"double", "single"}, "double") == "single";
    const long level = outP.getInt("compression", 0);
    if (level < 0 || level > 9) outP.fail("compression", "a gzip level from 0 (none) to 9");
    rc.snapshots.compression = static_cast<int>(level);
    rc.restartInterval = outR.getNonNegative("interval", 0.0);
    rc.logInterval = outL.getNonNegative("interval", rc.endTime / 20);
    outP.rejectUnknown();
    outR.rejectUnknown();
    outL.rejectUnknown();
    out.rejectUnknown();

    const Dict fns = root.subOrEmpty("functions");
    for (const std::string& name : fns.keys()) {
        const Dict f = fns.sub(name);
        rc.functions.push_back(makeFunctionObject(name, f));
        f.rejectUnknown();
    }
    // booking dissipation costs a second pass over the contacts: only when an energy budget is
    // asked for
    sim.trackEnergy = false;
    for (const auto& fo : rc.functions)
        if (fo->needsEnergyBooks()) sim.trackEnergy = true;
}

} // namespace dem
