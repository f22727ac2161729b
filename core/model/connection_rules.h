// Which connections two component types can have (the loader refuses the others).
#pragma once

#include <string>

#include "model/mechanism_template.h"

namespace cogform {

// Empty when a connection of this type between kinds a and b (in this order) is possible,
// otherwise the reason in plain words.
std::string ConnectionProblem(ConnectionType type, ComponentKind a, ComponentKind b,
                              const std::string& at);

}  // namespace cogform
