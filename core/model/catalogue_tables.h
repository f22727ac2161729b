// FORMAT.md's tables of component kinds and connections, made from the catalogues the loader and
// the solver read (component_kind.h, connection_catalogue.h), so the documentation cannot drift
// from what is accepted. `cogform catalogue` prints them; a test checks FORMAT.md holds them.
#pragma once

#include <string>

namespace cogform {

std::string ComponentTableMarkdown();
std::string ConnectionTableMarkdown();

}  // namespace cogform
