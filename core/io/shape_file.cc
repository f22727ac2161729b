#include "io/shape_file.h"

#include "io/mesh_io.h"

namespace cogform {

Result<std::unique_ptr<TargetShape>> LoadTargetShape(const std::string& path, const ShapeOptions& options,
                                                     const Eigen::Vector3d& extent) {
  auto mesh = ReadMesh(path);
  if (!mesh) return mesh.error();
  return PrepareTargetShape(*mesh, path, options, extent);
}

}  // namespace cogform
