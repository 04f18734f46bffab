// The run-time selection table of the contact laws: keyword -> factory. A new law is one new
// file (its class, with evaluate() and one line that instantiates the pair loop for it) plus one
// row in ContactLawTable.cpp.
#pragma once

#include "contact/ContactLaw.hpp"

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace dem {

class Dict;

/// What a law's constructor gets: its case-file block and the two materials.
struct ContactLawInput {
    const Dict& dict;
    const Material& a;
    const Material& b;
    /// largest effective mass this pair will see: it overlaps most (stiffness-from-overlap)
    double maxEffMass;
    /// diameter the overlap target refers to (the largest particle of the pair)
    double refDiameter;
};

using ContactLawFactory = std::function<std::unique_ptr<ContactLaw>(const ContactLawInput&)>;

/// The registry: keyword -> factory, in one plain table.
const std::vector<std::pair<std::string, ContactLawFactory>>& contactLawTable();

/// Builds the law named by the block's 'model' key; an unknown name lists the valid ones.
std::unique_ptr<ContactLaw> makeContactLaw(const ContactLawInput& in);

} // namespace dem
