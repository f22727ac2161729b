// Reading and writing triangle meshes: OBJ, STL (ASCII and binary), PLY (ASCII and binary
// little/big endian), OFF. Polygons are fan-triangulated; STL vertices are welded by exact
// coordinate equality. Errors name the file and, for text formats, the line.
#pragma once

#include <string>

#include "geometry/mesh.h"
#include "util/result.h"

namespace cogform {

Result<Mesh> ReadMesh(const std::string& path);
Status WriteObj(const Mesh& mesh, const std::string& path);
Status WriteBinaryStl(const Mesh& mesh, const std::string& path);

}  // namespace cogform
