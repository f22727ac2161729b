// Rigid sub-parts of the target shape (paper 3.2): the user splits the shape into labelled
// parts that move with the template's handles (a WIND-UP's arms and legs); the rest is the body.
// A part is given by cutting planes (the solid on the inner side of all of its planes; the first
// such part wins) or by a label per face (a point of the solid belongs to the part of its nearest
// face: right near the surface, a guess deep inside, so cut limbs with planes where you can).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "geometry/exact_shape.h"
#include "geometry/mesh.h"

namespace cogform {

struct CutPlane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, pointing into the part
};

struct ShapePart {
  std::string name;
  std::vector<int> handles;     // template components the part is held by; the first carries it
  std::vector<int> components;  // other template components that belong inside this part
  std::vector<CutPlane> planes; // empty when the part comes from face labels
  // A part given by face labels: the plane through its border with the rest of the shape
  // (normal into the part), for the solver to keep components on their side of; none when the
  // border is far from one plane (the part is then only checked, by its labels).
  std::optional<CutPlane> border_plane;
  int faces = 0;                // how many faces of the shape it has
  // On the inner side of all of its planes (false for a part given by face labels).
  bool Contains(const Eigen::Vector3d& p) const;
  // What the solver keeps components on the right side of: the cutting planes, or the border.
  std::vector<CutPlane> SolverPlanes() const;
};

struct ShapeSegmentation {
  std::string source;
  std::vector<ShapePart> parts;  // the moving parts; the body is everything else
  std::vector<int> face_part;    // per triangle of the placed mesh: index into parts, -1: body
  // The part a component belongs to (-1: the body).
  int PartOfComponent(int component) const;
  // The part of a point of the solid (see above).
  int PartAt(const ExactShape& shape, const Eigen::Vector3d& p) const;
  std::string PartName(int part) const { return part < 0 ? "body" : parts[part].name; }
};

// Labels each face by the first part whose planes all have the face's centre on their inner side.
std::vector<int> LabelFacesByPlanes(const Mesh& mesh, const std::vector<ShapePart>& parts);

// Fits the border plane of every part given by face labels (least squares through the edges
// between its faces and the others'); kept when the border lies within a tenth of its radius
// of the plane, as a limb cut off by hand does.
void FitBorderPlanes(const Mesh& mesh, ShapeSegmentation* segmentation);

}  // namespace cogform
