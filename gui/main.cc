// cogform-gui: the interactive editor. Thin: parse arguments, run the editor.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "geometry/target_shape.h"
#include "gui/editor.h"
#include "io/file_cache.h"
#include "io/json_util.h"

#ifndef COGFORM_SOURCE_DIR
#define COGFORM_SOURCE_DIR "."
#endif

namespace {

const char* kUsage =
    "usage: cogform-gui [--template T] [--shape MESH] [--shape-size MM] [--shape-up x|y|z] [--shape-yaw DEG]\n"
    "                   [--offset X,Y,Z] [--segmentation SEG.json] [--session FILE]\n"
    "                   [--script EDITS.json] [--screenshot OUT.png] [--report OUT.json] [--exit]\n"
    "                   [--probe FILE] [--artefacts DIR] [--size WxH] [--shape-opacity 0..1] [--simulate]\n"
    "                   [--export DIR]   (export the printable parts before quitting, shown in the last frame)\n"
    "                   [--cache DIR|none]   (where the shape's distance field and shell are kept; default\n"
    "                   $XDG_CACHE_HOME/cogform or ~/.cache/cogform)\n"
    "With no template and shape it opens DRIVETRAIN in the project's car (assets/car.obj).\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace cogform;
  gui::EditorOptions o;
  o.template_path = std::string(COGFORM_SOURCE_DIR) + "/templates/drivetrain.json";
  o.shape_path = std::string(COGFORM_SOURCE_DIR) + "/assets/car.obj";
  o.cache_dir = DefaultCacheDir();
  for (int i = 1; i < argc; ++i) {
    std::string k = argv[i];
    if (k == "--exit") {
      o.exit_after_script = true;
      continue;
    }
    if (k == "--simulate") {
      o.simulate_at_end = true;
      continue;
    }
    if (k == "--help" || k == "-h") {
      std::printf("%s", kUsage);
      return 0;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "cogform-gui: option '%s' needs a value\n%s", k.c_str(), kUsage);
      return 2;
    }
    std::string v = argv[++i];
    if (k == "--template") o.template_path = v;
    else if (k == "--shape") o.shape_path = v;
    else if (k == "--session") o.session_path = v;
    else if (k == "--script") o.script_path = v;
    else if (k == "--screenshot") o.screenshot_path = v;
    else if (k == "--report") o.report_path = v;
    else if (k == "--probe") o.probe_path = v;
    else if (k == "--artefacts") o.artefact_dir = v;
    else if (k == "--export") o.export_path = v;
    else if (k == "--shape-opacity") {
      char* end = nullptr;
      o.shape_opacity = std::strtof(v.c_str(), &end);
      if (*end || !(o.shape_opacity >= 0 && o.shape_opacity <= 1)) {
        std::fprintf(stderr, "cogform-gui: --shape-opacity takes a number from 0 to 1, not '%s'\n", v.c_str());
        return 2;
      }
    }
    else if (k == "--segmentation") o.session.segmentation_path = v;
    else if (k == "--cache") o.cache_dir = v == "none" ? "" : v;
    else if (k == "--shape-yaw") {
      char* end = nullptr;
      o.session.shape.yaw_deg = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end || !std::isfinite(o.session.shape.yaw_deg)) {
        std::fprintf(stderr, "cogform-gui: --shape-yaw takes a number of degrees, not '%s'\n", v.c_str());
        return 2;
      }
    } else if (k == "--offset") {
      auto offset = ParseOffset(v);
      if (!offset) {
        std::fprintf(stderr, "cogform-gui: %s\n", offset.error().message.c_str());
        return 2;
      }
      o.session.has_offset = true;
      o.session.offset = *offset;
    }
    else if (k == "--shape-size") {
      char* end = nullptr;
      o.session.shape.size_mm = std::strtod(v.c_str(), &end);
      if (*end || o.session.shape.size_mm <= 0) {
        std::fprintf(stderr, "cogform-gui: --shape-size takes a positive number of mm, not '%s'\n", v.c_str());
        return 2;
      }
    } else if (k == "--shape-up") {
      auto up = ParseUpAxis(v);
      if (!up) {
        std::fprintf(stderr, "cogform-gui: %s\n", up.error().message.c_str());
        return 2;
      }
      o.session.shape.up = *up;
    } else if (k == "--size") {
      if (std::sscanf(v.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 640 || o.height < 480) {
        std::fprintf(stderr, "cogform-gui: --size takes WxH of at least 640x480, not '%s'\n", v.c_str());
        return 2;
      }
    } else {
      std::fprintf(stderr, "cogform-gui: unknown option '%s'\n%s", k.c_str(), kUsage);
      return 2;
    }
  }
  // The export folder is tried before the editor opens, as the CLI does before its work.
  if (!o.export_path.empty())
    if (auto folder = PrepareOutputFolder(o.export_path); !folder) {
      std::fprintf(stderr, "cogform-gui: %s\n", folder.error().message.c_str());
      return 1;
    }
  if (!o.cache_dir.empty()) o.session.shape.grid.store = std::make_shared<FileSdfStore>(o.cache_dir);
  gui::Editor editor(o);
  return editor.Run();
}
