#define GL_GLEXT_PROTOTYPES
#include "gui/editor.h"

#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "geometry/component_mesh.h"
#include "gui/part_colors.h"
#include "gui/script_player.h"
#include "io/json_util.h"
#include "util/statistics.h"

namespace cogform::gui {
namespace {

bool IntersectPlane(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                    Eigen::Vector3d* hit) {
  double den = d.dot(n);
  if (std::abs(den) < 1e-9) return false;
  double t = (p - o).dot(n) / den;
  if (t <= 0) return false;
  *hit = o + t * d;
  return true;
}

// The point of the line (a, u) closest to the ray (o, d).
Eigen::Vector3d ClosestOnLine(const Eigen::Vector3d& a, const Eigen::Vector3d& u, const Eigen::Vector3d& o,
                              const Eigen::Vector3d& d) {
  Eigen::Vector3d w = a - o;
  double b = u.dot(d), den = 1 - b * b;
  if (den < 1e-9) return a;
  double s = (b * d.dot(w) - u.dot(w)) / den;
  return a + s * u;
}

constexpr int kLeftPanelWidth = 340, kRightPanelWidth = 290, kStatusBarHeight = 40;

// {x, y from the bottom, width, height}: OpenGL's way round.
std::array<int, 4> FromBottom(const PixelRect& r, int window_height) {
  return {r.x, window_height - r.y - r.height, r.width, r.height};
}

}  // namespace

WindowLayout LayoutOf(int width, int height) {
  const int panels_height = std::max(1, height - kStatusBarHeight);
  WindowLayout l;
  l.left_panel = {0, 0, kLeftPanelWidth, panels_height};
  l.right_panel = {width - kRightPanelWidth, 0, kRightPanelWidth, panels_height};
  l.status_bar = {0, panels_height, width, kStatusBarHeight};
  l.viewport = {kLeftPanelWidth, 0, std::max(1, width - kLeftPanelWidth - kRightPanelWidth), panels_height};
  return l;
}

Editor::Editor(EditorOptions options) : options_(std::move(options)) {}

Editor::~Editor() {
  worker_.reset();
  gpu_components_.clear();
  if (window_) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
}

bool Editor::InitWindow(std::string* error) {
  glfwSetErrorCallback([](int code, const char* text) { std::fprintf(stderr, "cogform-gui: GLFW error %d: %s\n", code, text); });
  if (!glfwInit()) {
    *error = "cannot open a window: GLFW found no display (is DISPLAY set? try xvfb-run)";
    return false;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  window_ = glfwCreateWindow(options_.width, options_.height, "cogform", nullptr, nullptr);
  if (!window_) {
    *error = "cannot create an OpenGL 3.3 core window";
    glfwTerminate();
    return false;
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(options_.script_path.empty() ? 1 : 0);
  glfwSetWindowUserPointer(window_, this);
  // Installed before ImGui's, which chains to it.
  glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int mods) {
    if (action == GLFW_PRESS || action == GLFW_REPEAT)
      static_cast<Editor*>(glfwGetWindowUserPointer(w))->key_presses_.push_back({key, mods});
  });
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; no imgui.ini beside the user's files
  ImGui::StyleColorsLight();
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  return renderer_.Init(error) && ui_layer_.Init(error);
}

int Editor::Run() {
  std::string error;
  if (!InitWindow(&error)) {
    std::fprintf(stderr, "cogform-gui: %s\n", error.c_str());
    return 1;
  }
  worker_ = std::make_unique<SolverWorker>([] { glfwPostEmptyEvent(); });
  if (!options_.session_path.empty()) {
    Command c{Command::Kind::kOpenSession};
    c.path = options_.session_path;
    c.options = options_.session;
    worker_->Post(c);
  } else {
    Command c{Command::Kind::kOpen};
    c.template_path = options_.template_path;
    c.shape_path = options_.shape_path;
    c.options = options_.session;
    worker_->Post(c);
  }
  std::snprintf(template_buf_, sizeof template_buf_, "%s", options_.template_path.c_str());
  std::snprintf(shape_buf_, sizeof shape_buf_, "%s", options_.shape_path.c_str());
  std::snprintf(session_buf_, sizeof session_buf_, "%s",
                options_.session_path.empty() ? "session.cogform.json" : options_.session_path.c_str());
  if (!options_.script_path.empty() || options_.exit_after_script) {
    // The script is read once the template is open (it names components by id); an unattended
    // run that cannot open its files stops with the reason.
    worker_->WaitIdle();
    view_ = worker_->View();
    if (!view_.has_session) {
      std::fprintf(stderr, "cogform-gui: %s\n", view_.message.c_str());
      return 1;
    }
  }
  while (!quit_) {
    Frame();
    if (glfwWindowShouldClose(window_)) Quit();
  }
  if (!options_.screenshot_path.empty()) {
    capture_path_ = options_.screenshot_path;
    Frame();  // the final state, drawn once more to be captured
  }
  return exit_code_;
}

void Editor::Quit() {
  if (quit_) return;
  worker_->WaitIdle();
  if (options_.simulate_at_end && !simulate_posted_) {
    simulate_posted_ = true;
    worker_->Post({Command::Kind::kSimulate});
    worker_->WaitIdle();
    view_ = worker_->View();
    // Show the motion where it is tightest, so the final screenshot is the sample that matters.
    if (view_.simulation && view_.simulation->worst_run >= 0) {
      show_motion_ = true;
      motion_seen_ = view_.simulation_version;
      motion_run_ = view_.simulation->worst_run;
      motion_sample_ = std::max(0, view_.simulation->runs[motion_run_].worst_sample);
    }
  }
  if (!options_.export_path.empty() && !export_posted_) {
    export_posted_ = true;
    view_ = worker_->View();
    PostExport(options_.export_path);
    worker_->WaitIdle();
    view_ = worker_->View();
    if (!view_.export_result || !view_.export_result->is_ok) exit_code_ = 3;
    std::printf("cogform-gui: %s\n", view_.message.c_str());
  }
  view_ = worker_->View();
  RebuildComponentMeshes();  // the figures below describe the final state
  // Closing the window never loses work: edits since the session opened are saved beside the
  // session file (unattended runs write only what they were asked to).
  if (!options_.exit_after_script && view_.can_undo) {
    std::string path = std::string(session_buf_) + ".autosave.json";
    SaveSession(path);
    worker_->WaitIdle();
    std::printf("cogform-gui: your edits are saved in %s (open it with --session)\n", path.c_str());
  }
  if (!options_.report_path.empty()) {
    Command c{Command::Kind::kWriteReport};
    c.path = options_.report_path;
    c.figures = Figures();
    worker_->Post(c);
    worker_->WaitIdle();
  }
  std::vector<double> steps = worker_->step_milliseconds();
  std::printf("cogform-gui: %d frames, median frame interval %.2f ms, work %.2f ms; during drags %zu frames, "
              "median interval %.2f ms, work %.2f ms; %zu solver drag steps (worker thread), median %.2f ms\n",
              frames_, Median(frame_ms_), Median(frame_work_ms_), drag_frame_ms_.size(), Median(drag_frame_ms_),
              Median(drag_frame_work_ms_), steps.size(), Median(steps));
  std::fflush(stdout);
  quit_ = true;
}

WindowFigures Editor::Figures() const {
  WindowFigures f;
  if (view_.mechanism)
    for (size_t i = 0; i < view_.mechanism->components.size(); ++i) {
      Eigen::Vector2d p;
      if (PixelOf(static_cast<int>(i), &p)) f.component_pixels.push_back({view_.mechanism->components[i].id, p});
    }
  std::vector<double> steps = worker_->step_milliseconds();
  f.frames = frames_;
  f.frame_ms_median = Median(frame_ms_);
  f.drag_frames = static_cast<int>(drag_frame_ms_.size());
  f.drag_frame_ms_median = Median(drag_frame_ms_);
  f.frame_work_ms_median = Median(frame_work_ms_);
  f.drag_frame_work_ms_median = Median(drag_frame_work_ms_);
  f.solver_drag_steps = static_cast<int>(steps.size());
  f.solver_drag_step_ms_median = Median(steps);
  f.width = width_, f.height = height_;
  f.camera = camera_.pose();
  f.paused = view_.is_paused;
  f.simulation = view_.simulation;
  f.message = view_.message;
  return f;
}

void Editor::Frame() {
  double start = glfwGetTime();
  if (last_frame_start_ > 0) {
    double ms = (start - last_frame_start_) * 1e3;
    frame_ms_.push_back(ms);
    if (dragging_ >= 0) drag_frame_ms_.push_back(ms);
  }
  last_frame_start_ = start;
  // Frames as fast as they come only while the pointer moves something or a script plays.
  // Otherwise, solving included, the window waits for input or a finished command (the worker
  // wakes it), redrawing at most every 50 ms for progress: on a software rasteriser each frame
  // takes CPU from the solve, the fit or the export it would show.
  bool active = dragging_ >= 0 || orbiting_ || panning_ || script_ || !options_.script_path.empty();
  if (active) glfwPollEvents();
  else glfwWaitEventsTimeout(0.05);
  double work_start = glfwGetTime();
  glfwGetFramebufferSize(window_, &width_, &height_);
  layout_ = LayoutOf(width_, height_);

  view_ = worker_->View();
  if (view_.has_session && !framed_ && view_.shape_mesh) {
    Box3 b = BoundingBox(*view_.shape_mesh);
    camera_.Frame(b.min, b.max, double(layout_.viewport.width) / layout_.viewport.height);
    framed_ = true;
  }
  if (view_.loaded_view_version != applied_view_) {
    applied_view_ = view_.loaded_view_version;
    if (view_.loaded_camera) camera_.SetPose(*view_.loaded_camera);
  }
  RebuildComponentMeshes();
  UpdateShapeMeshes();

  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  HandleInput();
  if (!options_.script_path.empty()) StepScript();
  else if (options_.exit_after_script && frames_ > 3 && !view_.is_busy) Quit();
  double waited_ms = WaitForDragStep();
  if (play_motion_ && ShownRun()) motion_sample_ = (motion_sample_ + 1) % static_cast<int>(ShownRun()->inputs.size());
  DrawPanels();
  DrawConstraintPanel();
  DrawMotionPanel();
  DrawExportPanel();
  DrawStatusBar();
  ImGui::Render();

  DrawScene();
  DrawUi();
  frames_++;
  if (!options_.probe_path.empty() && frames_ % 10 == 0) WriteProbe();
  if (!capture_path_.empty()) {
    Screenshot(capture_path_);
    capture_path_.clear();
  }
  glfwSwapBuffers(window_);
  // The work of this frame (input, panels, drawing, swap) without the idle wait for events.
  double work_ms = (glfwGetTime() - work_start) * 1e3 - waited_ms;
  frame_work_ms_.push_back(work_ms);
  if (dragging_ >= 0) drag_frame_work_ms_.push_back(work_ms);
}

double Editor::WaitForDragStep() {
  if (!drag_posted_) return 0;
  drag_posted_ = false;
  // The step of a target just posted gets the machine to itself for what is left of a display
  // refresh after drawing: a software rasteriser takes both cores while it draws, so a step
  // made beside a frame is about twice as slow (TAPPING's worker step was 2.1x the CLI's). When
  // it finishes in time, this frame shows its result rather than the one before.
  std::vector<double> recent(frame_work_ms_.end() - std::min<size_t>(frame_work_ms_.size(), 30), frame_work_ms_.end());
  const double budget = std::max(0.0, kDisplayRefreshSeconds - 1e-3 * Median(recent));
  const double start = glfwGetTime();
  if (budget > 0 && worker_->WaitCommandsFor(budget)) {
    view_ = worker_->View();
    RebuildComponentMeshes();
    UpdateShapeMeshes();
  }
  return (glfwGetTime() - start) * 1e3;
}

void Editor::RebuildComponentMeshes() {
  if (!view_.mechanism) return;
  size_t n = view_.mechanism->components.size();
  if (view_.design.parts.size() != n) return;
  // During playback the parts are drawn where the simulation puts them at the chosen sample.
  const DriverRun* run = ShownRun();
  uint64_t key = run ? (static_cast<uint64_t>(motion_run_) << 32) + motion_sample_ + 1 : 0;
  if (view_.version == meshes_version_ && component_meshes_.size() == n && key == shown_key_) return;
  meshes_version_ = view_.version;
  shown_key_ = key;
  Design shown = run ? PoseAt(*view_.mechanism, *view_.simulated_design, *run, run->inputs[motion_sample_], motion_sample_)
                     : view_.design;
  component_meshes_.resize(n);
  while (gpu_components_.size() < n) gpu_components_.push_back(std::make_unique<GpuMesh>());
  for (size_t i = 0; i < n; ++i) {
    double spin = run && !run->spin_angles.empty() ? run->spin_angles[motion_sample_][i] : 0;
    component_meshes_[i] = ComponentMesh(view_.mechanism->components[i].kind, shown.parts[i], 32, spin);
    gpu_components_[i]->Upload(component_meshes_[i]);
  }
  std::vector<Eigen::Vector3f> paths;
  if (run)
    for (const auto& traj : run->trajectories)
      for (size_t k = 1; k < traj.points.size(); ++k)
        paths.push_back(traj.points[k - 1].cast<float>()), paths.push_back(traj.points[k].cast<float>());
  gpu_paths_.UploadLines(paths);
  // Blue crosses at the user constraints' targets.
  std::vector<Eigen::Vector3f> marks;
  for (const auto& u : view_.design.user) {
    Eigen::Vector3f t = u.target.cast<float>();
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3f e = Eigen::Vector3f::Zero();
      e[k] = 4;
      marks.push_back(t - e), marks.push_back(t + e);
    }
  }
  gpu_markers_.UploadLines(marks);
}

void Editor::UpdateShapeMeshes() {
  if (!view_.shape_mesh || !view_.display_levels || view_.display_levels->empty()) return;
  const std::vector<DisplayLevel>& levels = *view_.display_levels;
  const bool new_shape = uploaded_shape_ != view_.shape_version;
  if (new_shape) shape_box_ = BoundingBox(*view_.shape_mesh);
  const Box3& box = shape_box_;
  const size_t level = ChooseDisplayLevel(levels, box.size().maxCoeff(),
                                          camera_.PixelsPerMm(0.5 * (box.min + box.max), layout_.viewport.height),
                                          kMaxDisplayCellPixels);
  const DriverRun* run = ShownRun();
  const uint64_t key = run ? (static_cast<uint64_t>(motion_run_) << 32) + motion_sample_ + 1 : 0;
  if (new_shape || level != shown_level_) {
    gpu_shape_.Upload(levels[level].body);
    parts_key_ = ~uint64_t(0);
  }
  if (new_shape) {
    double pad = 0.25 * box.size().head<2>().maxCoeff(), step = 10;
    std::vector<Eigen::Vector3f> lines;
    double x0 = std::floor((box.min.x() - pad) / step) * step, x1 = box.max.x() + pad;
    double y0 = std::floor((box.min.y() - pad) / step) * step, y1 = box.max.y() + pad;
    for (double x = x0; x <= x1; x += step) lines.emplace_back(x, y0, 0), lines.emplace_back(x, y1, 0);
    for (double y = y0; y <= y1; y += step) lines.emplace_back(x0, y, 0), lines.emplace_back(x1, y, 0);
    gpu_ground_.UploadLines(lines);
  }
  uploaded_shape_ = view_.shape_version;
  shown_level_ = level;
  // The segmentation's moving parts; during playback each rides on its first handle, turned as
  // the link that carries it (paper 3.2).
  if (parts_key_ != key) {
    parts_key_ = key;
    const std::vector<Mesh>& parts = levels[level].parts;
    gpu_parts_.resize(parts.size());
    for (size_t p = 0; p < parts.size(); ++p) {
      Mesh m = parts[p];
      const PartMotion* motion = nullptr;
      if (run)
        for (const auto& pm : run->parts)
          if (pm.part == view_.part_names[p] && motion_sample_ < static_cast<int>(pm.handle.size())) motion = &pm;
      if (motion)
        for (auto& v : m.vertices) v = motion->At(motion_sample_, v);
      if (!gpu_parts_[p]) gpu_parts_[p] = std::make_unique<GpuMesh>();
      gpu_parts_[p]->Upload(m);
    }
  }
}

int Editor::Pick(double px, double py, Eigen::Vector3d* hit) const {
  if (!view_.mechanism || width_ <= 0) return -1;
  Eigen::Vector3d o, d;
  const PixelRect& vp = layout_.viewport;
  camera_.Ray(px - vp.x, py - vp.y, vp.width, vp.height, &o, &d);
  int best = -1;
  double best_t = 1e300;
  for (size_t i = 0; i < component_meshes_.size(); ++i) {
    double t;
    if (RayHitsMesh(component_meshes_[i], o, d, &t) && t < best_t) best_t = t, best = static_cast<int>(i);
  }
  if (best >= 0 && hit) *hit = o + best_t * d;
  return best;
}

bool Editor::PixelOf(int c, Eigen::Vector2d* pixel) const {
  if (c < 0 || c >= static_cast<int>(component_meshes_.size()) || component_meshes_[c].vertices.empty()) return false;
  // Points between the centre and the rim (the centre itself is often where an axle ends flush),
  // kept only where the part is picked in a small neighbourhood too, away from its edges.
  Eigen::Vector3d centre = view_.design.position(c);
  const PixelRect& vp = layout_.viewport;
  for (const auto& v : component_meshes_[c].vertices) {
    if ((v - centre).norm() < 1e-6) continue;
    Eigen::Vector2d px;
    if (!camera_.Project(centre + 0.6 * (v - centre), vp.width, vp.height, &px)) continue;
    if (px.x() < 8 || px.x() >= vp.width - 8 || px.y() < 8 || px.y() >= vp.height - 8) continue;  // under a panel
    px += Eigen::Vector2d(vp.x, vp.y);
    bool is_clear = true;
    for (auto [dx, dy] : {std::pair{0, 0}, {-4, 0}, {4, 0}, {0, -4}, {0, 4}})
      is_clear = is_clear && Pick(px.x() + dx, px.y() + dy, nullptr) == c;
    if (is_clear) {
      *pixel = px;
      return true;
    }
  }
  return false;
}

void Editor::BeginDrag(int component, const Eigen::Vector3d& grab, bool along_axis) {
  if (!view_.mechanism || component < 0) return;
  dragging_ = component;
  drag_along_axis_ = along_axis;
  Eigen::Vector3d position = view_.design.position(component);
  drag_offset_ = position - grab;
  drag_plane_point_ = grab;
  drag_plane_normal_ = -camera_.forward();
  // A wheel stays on the ground: drag it in the horizontal plane unless the view is edge-on.
  bool on_ground = view_.mechanism->components[component].kind == ComponentKind::kWheel && view_.mechanism->ground() >= 0;
  if (on_ground && std::abs(camera_.forward().z()) > 0.2) drag_plane_normal_ = Eigen::Vector3d::UnitZ();
  // Nothing is solved until the pointer moves. A step to where the part already is would cost a
  // solve and leave the first real step no motion to continue from (DragContinuation), so that a
  // scripted drag would no longer be the CLI's step for step (WIND-UP's worker steps were 2.7x
  // the CLI's). A press released without moving pins the part where it is (the release's user
  // constraint).
  drag_target_ = position;
}

void Editor::DragTo(const Eigen::Vector3d& target) {
  if (dragging_ < 0) return;
  drag_target_ = target;
  Command c{Command::Kind::kDragTo};
  c.component = dragging_;
  c.target = target;
  worker_->Post(c);
  drag_posted_ = true;
}

void Editor::EndDrag() {
  if (dragging_ < 0) return;
  Command c{Command::Kind::kRelease};
  c.component = dragging_;
  c.target = drag_target_;
  worker_->Post(c);
  dragging_ = -1;
}

void Editor::HandleShortcut(int key, int mods) {
  bool ctrl = mods & GLFW_MOD_CONTROL, shift = mods & GLFW_MOD_SHIFT;
  if (ctrl && key == GLFW_KEY_Z) worker_->Post({shift ? Command::Kind::kRedo : Command::Kind::kUndo});
  if (ctrl && key == GLFW_KEY_Y) worker_->Post({Command::Kind::kRedo});
  if (ctrl && key == GLFW_KEY_S) SaveSession(session_buf_);
  if (ctrl && key == GLFW_KEY_Q) Quit();
  if (!ctrl && (key == GLFW_KEY_F || key == GLFW_KEY_HOME || key == GLFW_KEY_R) && view_.shape_mesh) {
    if (key != GLFW_KEY_F) camera_ = OrbitCamera();  // reset: the default orientation too
    Box3 b = BoundingBox(*view_.shape_mesh);
    camera_.Frame(b.min, b.max, double(layout_.viewport.width) / layout_.viewport.height);
  }
}

void Editor::HandleInput() {
  ImGuiIO& io = ImGui::GetIO();
  double mx, my;
  glfwGetCursorPos(window_, &mx, &my);
  // The framebuffer and the window have the same size here; scale in case they do not.
  int ww, wh;
  glfwGetWindowSize(window_, &ww, &wh);
  if (ww > 0) mx *= double(width_) / ww, my *= double(height_) / wh;
  bool ctrl = io.KeyCtrl, shift = io.KeyShift;

  if (!io.WantCaptureKeyboard)
    for (auto [key, mods] : key_presses_) HandleShortcut(key, mods);
  key_presses_.clear();

  if (script_ || forced_hover_ >= 0) {
    hovered_ = forced_hover_;
  } else if (!io.WantCaptureMouse && dragging_ < 0 && !orbiting_ && !panning_) {
    hovered_ = Pick(mx, my, nullptr);
  } else if (io.WantCaptureMouse && dragging_ < 0) {
    hovered_ = -1;
  }

  double dx = mx - last_x_, dy = my - last_y_;
  last_x_ = mx, last_y_ = my;
  if (!io.WantCaptureMouse) {
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
      Eigen::Vector3d hit;
      int c = Pick(mx, my, &hit);
      if (c >= 0 && !shift) BeginDrag(c, hit, ctrl);
      else if (shift) panning_ = true;
      else orbiting_ = true;
    }
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Middle)) panning_ = true;
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Right) && hovered_ >= 0 && view_.design.UserConstraintOf(hovered_) >= 0) {
      Command c{Command::Kind::kEdit};
      c.edit.kind = Edit::Kind::kRemoveUserConstraint;
      c.edit.component = hovered_;
      c.edit.json_path = "right click";
      worker_->Post(c);
    }
    if (io.MouseWheel != 0) camera_.Zoom(io.MouseWheel);
  }
  if (dragging_ >= 0 && !script_ && (dx != 0 || dy != 0)) {
    Eigen::Vector3d o, d, p;
    const PixelRect& vp = layout_.viewport;
    camera_.Ray(mx - vp.x, my - vp.y, vp.width, vp.height, &o, &d);
    if (drag_along_axis_) {
      Eigen::Vector3d axis = view_.design.axis(dragging_);
      DragTo(ClosestOnLine(drag_target_, axis, o, d));
    } else if (IntersectPlane(o, d, drag_plane_point_, drag_plane_normal_, &p)) {
      DragTo(p + drag_offset_);
    }
  }
  if (orbiting_) camera_.Orbit(dx, dy);
  if (panning_) camera_.Pan(dx, dy, layout_.viewport.height);
  if (ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
    if (dragging_ >= 0 && !script_) EndDrag();
    orbiting_ = panning_ = false;
  }
  if (ImGui::IsMouseReleased(ImGuiMouseButton_Middle)) panning_ = false;
}

void Editor::DrawScene() {
  const PixelRect& vp = layout_.viewport;
  renderer_.BeginFrame(FromBottom(vp, height_), camera_.View(), camera_.Projection(double(vp.width) / vp.height));
  renderer_.DrawLines(gpu_ground_, {0.7f, 0.72f, 0.75f, 1});
  if (!view_.mechanism) return;
  for (size_t i = 0; i < component_meshes_.size(); ++i) {
    if (component_meshes_[i].triangles.empty()) continue;
    renderer_.DrawSolid(*gpu_components_[i], PartColor(view_, static_cast<int>(i), {hovered_, dragging_, selected_}));
  }
  renderer_.DrawLines(gpu_markers_, {0.1f, 0.3f, 1.0f, 1});
  renderer_.DrawLines(gpu_paths_, {0.8f, 0.1f, 0.6f, 1});
  // While paused the dragged part shows where it was placed, as a ghost.
  if (view_.is_paused && dragging_ >= 0) {
    ComponentState ghost = view_.design.parts[dragging_];
    for (int k = 0; k < 3; ++k) ghost.x[k] = drag_target_[k];
    gpu_ghost_.Upload(ComponentMesh(view_.mechanism->components[dragging_].kind, ghost));
    renderer_.DrawTransparent(gpu_ghost_, {0.12f, 0.35f, 0.95f, 0.45f});
  }
  // The last export: its fixations solid, its cutaways see-through red.
  if (view_.export_result && uploaded_export_ != view_.export_version) {
    uploaded_export_ = view_.export_version;
    gpu_cutaways_.Upload(*view_.export_result->cutaways);
    gpu_fixations_.Upload(*view_.export_result->fixations);
  }
  if (show_export_ && view_.export_result) {
    if (!gpu_fixations_.empty()) renderer_.DrawOpaque(gpu_fixations_, {0.2f, 0.65f, 0.3f, 1});
    if (!gpu_cutaways_.empty()) renderer_.DrawTransparent(gpu_cutaways_, {0.95f, 0.1f, 0.05f, 0.5f});
  }
  if (options_.shape_opacity > 0) {
    renderer_.DrawTransparent(gpu_shape_, {0.85f, 0.86f, 0.9f, options_.shape_opacity});
    // The moving parts a little more opaque than the body, so the cut reads at a glance.
    for (size_t p = 0; p < gpu_parts_.size(); ++p) {
      Eigen::Vector4f tint = PartTint(static_cast<int>(p));
      tint[3] = std::min(1.0f, 1.5f * options_.shape_opacity);
      renderer_.DrawTransparent(*gpu_parts_[p], tint);
    }
  }
}

void Editor::DrawUi() {
  // The fixed panels cover their rectangles; their windows draw no background (BeginFixedPanel).
  std::vector<std::array<int, 4>> panels;
  for (const PixelRect* panel : {&layout_.left_panel, &layout_.right_panel, &layout_.status_bar})
    panels.push_back(FromBottom(*panel, height_));
  const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
  const double now = glfwGetTime();
  const bool pointer_busy = dragging_ >= 0 || orbiting_ || panning_;
  const bool may_hold = pointer_busy && now - ui_drawn_at_ < kBusyPanelRefreshSeconds;
  if (ui_layer_.Draw(ImGui::GetDrawData(), width_, height_, may_hold, panels, {bg.x, bg.y, bg.z, 1})) ui_drawn_at_ = now;
}

Eigen::Vector4f Editor::PartTint(int part) {
  static const Eigen::Vector4f kTints[] = {
      {0.1f, 0.7f, 0.75f, 1}, {0.6f, 0.35f, 0.85f, 1}, {0.4f, 0.75f, 0.25f, 1}, {0.85f, 0.5f, 0.75f, 1}};
  return kTints[part % 4];
}

void Editor::Screenshot(const std::string& path) {
  std::string error;
  if (!WritePng(path, width_, height_, renderer_.ReadPixels(width_, height_), &error))
    std::fprintf(stderr, "cogform-gui: %s\n", error.c_str());
}

void Editor::SaveSession(const std::string& path) {
  Command c{Command::Kind::kSaveSession};
  c.path = path;
  c.camera = camera_.pose();
  worker_->Post(c);
}

void Editor::WriteProbe() {
  nlohmann::json comps = nlohmann::json::object();
  if (view_.mechanism)
    for (size_t i = 0; i < view_.mechanism->components.size(); ++i) {
      Eigen::Vector2d p;
      if (PixelOf(static_cast<int>(i), &p)) comps[view_.mechanism->components[i].id] = {p.x(), p.y()};
    }
  nlohmann::json users = nlohmann::json::array(), positions = nlohmann::json::object();
  for (const auto& u : view_.design.user) users.push_back(view_.mechanism->components[u.component].id);
  if (view_.mechanism)
    for (size_t i = 0; i < view_.mechanism->components.size(); ++i) {
      const double* x = view_.design.parts[i].x;
      positions[view_.mechanism->components[i].id] = {x[0], x[1], x[2]};
    }
  nlohmann::json j = {{"ready", view_.has_session && !view_.is_busy && dragging_ < 0},
                      {"frame", frames_},
                      {"version", view_.version},
                      {"hovered", hovered_ >= 0 ? nlohmann::json(view_.mechanism->components[hovered_].id) : nlohmann::json()},
                      {"dragging", dragging_ >= 0},
                      {"components", comps},
                      {"positions", positions},
                      {"max_hard_residual", view_.max_hard_residual},
                      {"can_undo", view_.can_undo},
                      {"can_redo", view_.can_redo},
                      {"user_constraints", users},
                      {"message", view_.message}};
  WriteFileAtomically(options_.probe_path, j.dump());
}

}  // namespace cogform::gui
