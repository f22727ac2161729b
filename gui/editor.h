// The interactive editor: one window, the viewport with direct manipulation (paper 6.1), the
// panels, and the scripted replay that drives the same drag path the mouse does.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gui/camera.h"
#include "gui/renderer.h"
#include "gui/solver_worker.h"
#include "gui/ui_layer.h"

struct GLFWwindow;

namespace cogform::gui {

// A rectangle of the window in pixels, from its top-left corner.
struct PixelRect {
  int x = 0, y = 0, width = 1, height = 1;
};
// The fixed layout: panels left and right, a status bar below, the 3D viewport in between (it
// is drawn only there, which halves the fill work on a software rasteriser).
struct WindowLayout {
  PixelRect left_panel, right_panel, status_bar, viewport;
};
WindowLayout LayoutOf(int width, int height);
constexpr double kDisplayRefreshSeconds = 1.0 / 60;  // a common display's; Xvfb has none
// While the pointer moves a part or the view, the panels' figures change with every solver step.
// They are redrawn at most this often then; the viewport every frame.
constexpr double kBusyPanelRefreshSeconds = 0.1;
// The see-through shape is drawn at the coarsest display level whose grid cell is at most this
// many pixels across where the camera looks (at 0.3 opacity coarser cells start to show).
constexpr double kMaxDisplayCellPixels = 8;

struct EditorOptions {
  std::string template_path, shape_path, session_path;
  SessionOptions session;
  std::string script_path;      // --script: replay an edit script
  std::string screenshot_path;  // --screenshot: PNG of the final frame
  std::string report_path;      // --report: design.json of the final state plus the window's figures
  std::string probe_path;       // --probe: where each component is on screen, for input-driven tests
  std::string artefact_dir;     // --artefacts: hover, drag and sticky screenshots of the first drag
  bool exit_after_script = false;  // --exit: quit when the script is done (or once opened)
  bool simulate_at_end = false;    // --simulate: run the forward simulation before quitting
  std::string export_path;         // --export: cogform export into this folder before quitting
  std::string cache_dir;           // --cache: the export's shell kept here ("": in memory only)
  float shape_opacity = 0.3f;      // of the target shape drawn over the mechanism
  int width = 1280, height = 800;
};

class Editor {
 public:
  explicit Editor(EditorOptions options);
  ~Editor();
  // Opens the window and runs until it is closed; returns the process exit code.
  int Run();

  // The drag path, shared by the mouse and the script player.
  void BeginDrag(int component, const Eigen::Vector3d& grab_point, bool along_axis);
  void DragTo(const Eigen::Vector3d& target);
  void EndDrag();

 private:
  struct ScriptPlayer;

  bool InitWindow(std::string* error);
  void Frame();
  void HandleInput();
  void HandleShortcut(int key, int mods);
  void DrawScene();
  // The panels, from the UI layer when their draw lists did not change (or may wait).
  void DrawUi();
  void DrawPanels();
  void DrawConstraintPanel();
  void DrawStatusBar();
  void DrawMotionPanel();
  void DrawExportPanel();
  // Posts the export into folder; a design with fractional teeth gets whole ones first (an edit
  // that undo takes back), as cogform retarget does.
  void PostExport(const std::string& folder);
  // The simulation being shown, when it still belongs to the design on screen (else null).
  const DriverRun* ShownRun() const;
  void StepScript();
  void WriteProbe();
  void Screenshot(const std::string& path);
  void SaveSession(const std::string& path);
  void Quit();
  int Pick(double px, double py, Eigen::Vector3d* hit) const;
  bool PixelOf(int component, Eigen::Vector2d* pixel) const;  // a pixel where picking finds it
  void RebuildComponentMeshes();
  // The shape's body and moving parts at the display level the camera needs (and the ground).
  void UpdateShapeMeshes();
  // Waits, within a display refresh, for the step of a drag target posted this frame; the ms waited.
  double WaitForDragStep();
  // The tint a moving part of the segmented shape is drawn in (and named in, in the panel).
  static Eigen::Vector4f PartTint(int part);
  WindowFigures Figures() const;

  EditorOptions options_;
  GLFWwindow* window_ = nullptr;
  int width_ = 0, height_ = 0;                 // the window, pixels
  WindowLayout layout_;
  OrbitCamera camera_;
  Renderer renderer_;
  UiLayer ui_layer_;
  double ui_drawn_at_ = 0;  // when the panels were last drawn (glfwGetTime)
  std::unique_ptr<SolverWorker> worker_;
  WorkerView view_;
  uint64_t meshes_version_ = ~uint64_t(0), uploaded_shape_ = ~uint64_t(0), applied_view_ = 0;
  std::vector<Mesh> component_meshes_;
  std::vector<std::unique_ptr<GpuMesh>> gpu_components_;
  GpuMesh gpu_shape_, gpu_ground_, gpu_markers_, gpu_ghost_;
  std::vector<std::unique_ptr<GpuMesh>> gpu_parts_;  // the segmentation's moving parts
  uint64_t parts_key_ = ~uint64_t(0);               // the shown sample they were placed for
  size_t shown_level_ = ~size_t(0);                 // of the shape's display levels
  Box3 shape_box_;
  bool framed_ = false;

  // Interaction.
  int hovered_ = -1, selected_ = -1, dragging_ = -1;
  int forced_hover_ = -1;  // the script player's hover
  bool drag_along_axis_ = false;
  Eigen::Vector3d drag_plane_point_, drag_plane_normal_, drag_offset_, drag_target_;
  bool drag_posted_ = false;  // this frame posted a drag target (Frame waits briefly for its step)
  bool orbiting_ = false, panning_ = false;
  // Shortcut presses from GLFW's key callback: a press and release within one frame still count.
  std::vector<std::pair<int, int>> key_presses_;
  double last_x_ = 0, last_y_ = 0;
  bool show_only_violated_ = false;
  // Motion playback of the last forward simulation.
  bool show_motion_ = false, play_motion_ = false;
  int motion_run_ = 0, motion_sample_ = 0;
  uint64_t motion_seen_ = 0, shown_key_ = ~uint64_t(0);
  GpuMesh gpu_paths_;
  bool simulate_posted_ = false;
  // The Export panel: where to, the voxel (0: the default), solid; the last export's cutaways and
  // fixations in the viewport.
  char export_buf_[512] = "out/print";
  float export_voxel_ = 0;
  bool export_solid_ = false, show_export_ = true, export_posted_ = false;
  GpuMesh gpu_cutaways_, gpu_fixations_;
  uint64_t uploaded_export_ = 0;

  // Panel fields.
  char template_buf_[512] = {}, shape_buf_[512] = {}, session_buf_[512] = {};
  FabricationParameters fabrication_edit_;
  uint64_t fabrication_seen_ = ~uint64_t(0);
  float shape_scale_[3] = {1, 1, 1};
  int slab_axis_ = 0;
  float slab_cut_ = 0, slab_amount_ = 10;

  // Figures.
  std::vector<double> frame_ms_, drag_frame_ms_;            // between frame starts
  std::vector<double> frame_work_ms_, drag_frame_work_ms_;  // producing a frame, without idle waits
  double last_frame_start_ = 0;
  int frames_ = 0;
  std::string capture_path_;  // a screenshot of this frame is saved here, then cleared
  bool quit_ = false;
  int exit_code_ = 0;
  std::unique_ptr<ScriptPlayer> script_;
};

}  // namespace cogform::gui
