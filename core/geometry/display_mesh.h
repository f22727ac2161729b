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

// A shape as drawn at one level of detail: its body and its segmentation's moving parts.
struct DisplayLevel {
  int cells_per_side = 0;  // of ClusterVertices' grid; 0: the mesh itself
  Mesh body;
  std::vector<Mesh> parts;  // the faces labelled 0, 1, ... part_count - 1
};

// One level per entry of cells_per_side, in that order. face_part (one label per face, -1 for the
// body; empty: all body) splits each level into its body and part_count parts.
std::vector<DisplayLevel> DisplayLevels(const Mesh& mesh, const std::vector<int>& face_part, int part_count,
                                        const std::vector<int>& cells_per_side);

// The index of the coarsest level whose grid cell, seen at pixels_per_mm, is at most
// max_cell_pixels across; the finest level when none is. longest_side_mm is the mesh's box's.
// (A software rasteriser's cost is per triangle: a see-through shell drawn finer than a few
// pixels a cell costs more and shows nothing more.)
size_t ChooseDisplayLevel(const std::vector<DisplayLevel>& levels, double longest_side_mm, double pixels_per_mm,
                          double max_cell_pixels);

}  // namespace cogform
