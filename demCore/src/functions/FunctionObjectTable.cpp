// The one place that lists the function objects: add a row here for a new one.
#include "functions/FunctionObjectTable.hpp"

#include "io/TableChoice.hpp"

namespace dem {

std::unique_ptr<FunctionObject> makeEnergyFunction(const std::string& name, const Dict& d);
std::unique_ptr<FunctionObject> makeHeapAngleFunction(const std::string& name, const Dict& d);
std::unique_ptr<FunctionObject> makeWallForcesFunction(const std::string& name, const Dict& d);
std::unique_ptr<FunctionObject> makeTrackParticlesFunction(const std::string& name, const Dict& d);
std::unique_ptr<FunctionObject> makeWallStressesFunction(const std::string& name, const Dict& d);
std::unique_ptr<FunctionObject> makeRegionMassFunction(const std::string& name, const Dict& d);
std::unique_ptr<FunctionObject> makeCollisionSpectraFunction(const std::string& name,
                                                             const Dict& d);
std::unique_ptr<FunctionObject> makeForceDistributionFunction(const std::string& name,
                                                              const Dict& d);
std::unique_ptr<FunctionObject> makeFlowRateFunction(const std::string& name, const Dict& d);
std::unique_ptr<FunctionObject> makeResidenceTimeFunction(const std::string& name, const Dict& d);
std::unique_ptr<FunctionObject> makeMixingFunction(const std::string& name, const Dict& d);
std::unique_ptr<FunctionObject> makeBreakageFunction(const std::string& name, const Dict& d);
std::unique_ptr<FunctionObject> makePartitionFunction(const std::string& name, const Dict& d);
std::unique_ptr<FunctionObject> makeCoarseGrainingFunction(const std::string& name, const Dict& d);
std::unique_ptr<FunctionObject> makeWearFunction(const std::string& name, const Dict& d);

const std::vector<FunctionObjectType>& functionObjectTable() {
    static const std::vector<FunctionObjectType> table = {
        {"energy", &makeEnergyFunction},
        {"heapAngle", &makeHeapAngleFunction},
        {"wallForces", &makeWallForcesFunction},
        {"trackParticles", &makeTrackParticlesFunction},
        {"wallStresses", &makeWallStressesFunction},
        {"regionMass", &makeRegionMassFunction},
        {"collisionSpectra", &makeCollisionSpectraFunction},
        {"forceDistribution", &makeForceDistributionFunction},
        {"flowRate", &makeFlowRateFunction},
        {"residenceTime", &makeResidenceTimeFunction},
        {"mixing", &makeMixingFunction},
        {"breakage", &makeBreakageFunction},
        {"partition", &makePartitionFunction},
        {"coarseGraining", &makeCoarseGrainingFunction},
        {"wear", &makeWearFunction},
    };
    return table;
}

std::unique_ptr<FunctionObject> makeFunctionObject(const std::string& name, const Dict& d) {
    return chooseRow(d, "type", functionObjectTable()).make(name, d);
}

} // namespace dem
