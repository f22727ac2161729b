// A lighter copy of a mesh for drawing: vertices clustered on a grid (cell = the bounding box's
// longest side / cells_per_side) and merged, faces that collapse dropped. For the viewport only:
// containment and every check use the full mesh.
#pragma once

#include "geometry/mesh.h"

namespace cogform {

Mesh ClusterVertices(const Mesh& mesh, int cells_per_side);

}  // namespace cogform
