// The one place that lists the contact laws: add a row here for a new law.
#include "laws/ContactLawTable.hpp"
#include "io/Dict.hpp"

namespace dem {

std::unique_ptr<ContactLaw> makeLinearSpringDashpot(const ContactLawInput& in);
std::unique_ptr<ContactLaw> makeHertzMindlin(const ContactLawInput& in);

const std::vector<std::pair<std::string, ContactLawFactory>>& contactLawTable() {
    static const std::vector<std::pair<std::string, ContactLawFactory>> table = {
        {"linearSpringDashpot", &makeLinearSpringDashpot},
        {"hertzMindlin", &makeHertzMindlin},
    };
    return table;
}

std::unique_ptr<ContactLaw> makeContactLaw(const ContactLawInput& in) {
    std::vector<std::string> names;
    for (const auto& entry : contactLawTable())
        names.push_back(entry.first);
    const std::string model = in.dict.getChoice("model", names);
    for (const auto& entry : contactLawTable())
        if (entry.first == model) return entry.second(in);
    return nullptr; // unreachable: getChoice refused unknown names
}

} // namespace dem
