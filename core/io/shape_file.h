// A target shape read from its mesh file and placed (geometry/target_shape.h takes meshes; the
// file is opened here, at io's edge).
#pragma once

#include <memory>
#include <string>

#include "geometry/target_shape.h"
#include "util/result.h"

namespace cogform {

Result<std::unique_ptr<TargetShape>> LoadTargetShape(const std::string& path, const ShapeOptions& options,
                                                     const Eigen::Vector3d& extent);

}  // namespace cogform
