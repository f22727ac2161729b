// Reads a segmentation of the placed target shape (templates/FORMAT.md, "Segmentation"):
//   {"parts": [{"name": "arm_left", "handles": ["hand_l"], "components": [],
//               "planes": [{"point": [x, y, z], "normal": [nx, ny, nz]}]}],
//    "face_labels": "labels.txt"}
// Planes are in the placed shape's frame (mm) with normals into the part. Instead of planes, a
// label file names one part per triangle of the shape file, in its order ("body" for the rest).
#pragma once

#include <string>

#include "geometry/shape_segmentation.h"
#include "geometry/target_shape.h"
#include "model/mechanism_template.h"
#include "util/result.h"

namespace cogform {

Result<ShapeSegmentation> LoadSegmentation(const std::string& path, const MechanismTemplate& t,
                                           const TargetShape& shape);
// The same from the file's text (path names it in messages; a label file is found beside it).
Result<ShapeSegmentation> ParseSegmentation(const std::string& text, const std::string& path, const MechanismTemplate& t,
                                            const TargetShape& shape);

}  // namespace cogform
