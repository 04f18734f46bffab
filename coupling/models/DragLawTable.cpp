// The drag laws by name (constant/couplingProperties `drag`): one row per law, its factory
// defined in the law's own file.
#include "DragLaw.hpp"

namespace demfoam {

std::unique_ptr<DragLaw> makeSchillerNaumannDrag();
std::unique_ptr<DragLaw> makeDiFeliceDrag();
std::unique_ptr<DragLaw> makeGidaspowDrag();
std::unique_ptr<DragLaw> makeKochHillDrag();
std::unique_ptr<DragLaw> makeBeetstraDrag();

const ModelTable<DragLawFactory>& dragLawTable() {
    static const ModelTable<DragLawFactory> table = {
        {"SchillerNaumann", makeSchillerNaumannDrag},
        {"DiFelice", makeDiFeliceDrag},
        {"Gidaspow", makeGidaspowDrag},
        {"KochHill", makeKochHillDrag},
        {"Beetstra", makeBeetstraDrag},
    };
    return table;
}

std::unique_ptr<DragLaw> makeDragLaw(const std::string& name) {
    return findModel(dragLawTable(), name, "drag law")();
}

} // namespace demfoam
