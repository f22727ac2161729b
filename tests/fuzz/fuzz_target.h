// The loaders the fuzz targets feed (fuzz_target.cc names them), by target name.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace cogform::fuzz {

bool IsTarget(const std::string& target);
// Every target's name, comma separated (for a usage line).
std::string TargetNames();
// Feeds one input to the target's loader; an unknown target aborts.
void Run(const std::string& target, const uint8_t* data, size_t size);

}  // namespace cogform::fuzz
