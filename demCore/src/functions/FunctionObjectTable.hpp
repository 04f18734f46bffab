// The run-time selection table of function objects: the 'type' of a block of the case's
// 'functions' -> its factory. A new function object is one new file (its class and its
// make... factory) plus one row in FunctionObjectTable.cpp.
#pragma once

#include "functions/FunctionObject.hpp"

#include <memory>
#include <string>
#include <vector>

namespace dem {

using FunctionObjectFactory = std::unique_ptr<FunctionObject> (*)(const std::string& name,
                                                                  const Dict& d);

struct FunctionObjectType {
    const char* name;
    FunctionObjectFactory make;
};

/// The registry, in the order the error messages list it.
const std::vector<FunctionObjectType>& functionObjectTable();

/// Builds the function object named by the block's 'type' key; an unknown type lists the
/// valid ones.
std::unique_ptr<FunctionObject> makeFunctionObject(const std::string& name, const Dict& d);

} // namespace dem
