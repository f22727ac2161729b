// A lighter copy of a mesh for drawing: vertices clustered on a grid (cell = the bounding box's
// longest side / cells_per_side) and merged, faces that collapse dropped. For the viewport only:
// containment and every check use the full mesh.
#pragma once

#include "geometry/mesh.h"

namespace cogform {

// source_faces, when given, receives for each face of the result the index of the face it came
// from (so per-face labels, like a segmentation's, carry over).
Mesh ClusterVertices(const Mesh& mesh, int cells_per_side, std::vector<int>* source_faces = nullptr);

// The faces whose label is `label` (face_label: one per face), with only the vertices they use.
Mesh FacesLabelled(const Mesh& mesh, const std::vector<int>& face_label, int label);

}  // namespace cogform
