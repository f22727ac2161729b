// What an export writes into its folder (FABRICATION.md 5.8): one binary STL per part named after
// it, parts.3mf with one named object per part in the assembled pose, fabrication.vdb with the
// named grids (shape, shell, fixations, cut/..., part/...) and their parameters as metadata,
// fabrication.json with every part's figures, the cutaways, fixations and every check with its
// worst value and place, and preview.png. Files are written beside the folder's content in a
// staging folder first and moved in at the end: a failed or cancelled export leaves what was
// there before, and files of an earlier export that this one does not write are removed.
#pragma once

#include <map>
#include <string>

#include "fabrication/assembly.h"
#include "fabrication/fab_check.h"

namespace cogform {

struct ExportInfo {
  std::string template_file, template_name, shape_file, design_file, segmentation_file;
  std::map<std::string, std::string> options;  // as given, for the record
};

// The file a part's mesh is written to ("gear_a.stl"): its name with anything but letters,
// digits, '-', '_' and '.' replaced.
std::string PartFileName(const std::string& part);

Status WriteFabrication(const Fabrication& f, const FabChecks& checks, const FabOptions& options, const ExportInfo& info,
                        const std::string& out_dir, const Progress& progress);

// The end of every export (the CLI's and the editor's): the checks of the meshes
// (CheckFabrication) and the writing of the files, side by side, since neither keeps both cores
// busy for long; then fabrication.json with the checks, and everything moved in as above. The
// progress sees one step, "check the meshes and write the files". A failed check still writes.
Result<FabChecks> CheckAndWriteFabrication(const Fabrication& f, const FabOptions& options, const ExportInfo& info,
                                           const std::string& out_dir, const Progress& progress);

}  // namespace cogform
