// 3MF files (lib3mf 1.8, Debian's): one named mesh object and one build item per printed part,
// in millimetres, in the assembled pose (PrusaSlicer then asks whether to load them as one
// object of several parts; FABRICATION.md 2.5).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "geometry/mesh.h"
#include "util/result.h"

namespace cogform {

struct Named3mfObject {
  std::string name;
  const Mesh* mesh = nullptr;
};

// lib3mf's calls (writing and reading) take turns across threads.

// Written through a temporary file and a rename.
Status Write3mf(const std::vector<Named3mfObject>& objects, const std::string& path);

struct Read3mfObject {
  std::string name;
  int triangles = 0, vertices = 0;
  bool manifold_and_oriented = false;  // lib3mf's own opinion, a second one beside CheckMesh
};
Result<std::vector<Read3mfObject>> Read3mf(const std::string& path);

}  // namespace cogform
