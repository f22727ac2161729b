// The target shape's level set S and the outer shell O of thickness d_O inside it (paper 7.1):
// O = max(S, -(S + d_O)) on a band of exact distances d_O + 4 h deep (band arithmetic: 50 to 130
// times cheaper than OpenVDB's offset filter, FABRICATION.md 4.3). A solid body (d_O infinite) is S.
// Both are the export's most expensive grids, so they are kept per (mesh, h, d_O) in memory and,
// given a folder, on disk.
#pragma once

#include <string>

#include "fabrication/fab_grid.h"
#include "geometry/mesh.h"

namespace cogform {

struct ShellGrids {
  FabGrid shape;  // S
  FabGrid shell;  // O
  bool from_cache = false;
};

// mesh: the placed (and edited) target shape, closed. cache_dir: "" for memory only.
Result<ShellGrids> BuildShell(const Mesh& mesh, double voxel_mm, double d_O, bool solid, const std::string& cache_dir,
                              const Progress& progress);

// The key the cache files by: the mesh's bytes, h, d_O and solidity.
std::string ShellCacheKey(const Mesh& mesh, double voxel_mm, double d_O, bool solid);

}  // namespace cogform
