// A 64-bit FNV-1a fingerprint of bytes: the key caches file their entries by (a shape's distance
// field, its shell). Not cryptographic: a collision needs two different inputs of one user.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

namespace cogform {

class Fingerprint {
 public:
  void Add(const void* data, size_t n) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 1099511628211ull;
  }
  void Add(double v) { Add(&v, sizeof v); }
  uint64_t value() const { return h_; }
  std::string Hex() const {
    char buf[24];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
    return buf;
  }

 private:
  uint64_t h_ = 1469598103934665603ull;
};

}  // namespace cogform
