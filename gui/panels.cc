// The editor's panels: files and session, undo and redo, pause, fabrication parameters, shape
// edits, user constraints with priorities, solver figures; the constraint list; the status bar.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "gui/editor.h"
#include "gui/status_text.h"
#include "util/statistics.h"

namespace cogform::gui {
namespace {

const ImVec4 kRed(0.8f, 0.1f, 0.1f, 1), kGreen(0.1f, 0.5f, 0.2f, 1), kBlue(0.1f, 0.3f, 0.9f, 1);

// A window of the fixed layout. It draws no background: the renderer fills the panels' rectangles
// before them, with a clear where ImGui would blend a quad over every pixel.
void BeginFixedPanel(const char* name, const PixelRect& r, ImGuiWindowFlags flags) {
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y));
  ImGui::SetNextWindowSize(ImVec2(r.width, r.height));
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0, 0, 0, 0));
  ImGui::Begin(name, nullptr, flags | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize);
  ImGui::PopStyleColor();
}

// A message in colour that wraps at the panel's edge: a refusal's reasons or a failed check's
// place are longer than a panel is wide, and a cut line hides the part that says what to do.
void ColoredWrappedText(const ImVec4& color, const std::string& text) {
  ImGui::PushStyleColor(ImGuiCol_Text, color);
  ImGui::TextWrapped("%s", text.c_str());
  ImGui::PopStyleColor();
}

}  // namespace

void Editor::DrawPanels() {
  BeginFixedPanel("cogform", layout_.left_panel, ImGuiWindowFlags_NoCollapse);

  if (ImGui::CollapsingHeader("Template and shape", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::InputText("template", template_buf_, sizeof template_buf_);
    ImGui::InputText("shape", shape_buf_, sizeof shape_buf_);
    if (ImGui::Button("Open")) {
      Command c{Command::Kind::kOpen};
      c.template_path = template_buf_;
      c.shape_path = shape_buf_;
      c.options = options_.session;
      worker_->Post(c);
      framed_ = false;
    }
    ImGui::InputText("session", session_buf_, sizeof session_buf_);
    if (ImGui::Button("Save session (Ctrl+S)")) SaveSession(session_buf_);
    ImGui::SameLine();
    if (ImGui::Button("Load session")) {
      Command c{Command::Kind::kOpenSession};
      c.path = session_buf_;
      c.options = options_.session;  // for its distance-field cache
      worker_->Post(c);
    }
  }

  ImGui::BeginDisabled(!view_.can_undo);
  std::string undo = "Undo " + view_.undo_label;
  if (ImGui::Button(undo.c_str())) worker_->Post({Command::Kind::kUndo});
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!view_.can_redo);
  std::string redo = "Redo " + view_.redo_label;
  if (ImGui::Button(redo.c_str())) worker_->Post({Command::Kind::kRedo});
  ImGui::EndDisabled();
  if (view_.is_fitting) {
    ImGui::ProgressBar(static_cast<float>(view_.fit_fraction), ImVec2(-1, 0), view_.fit_stage.c_str());
    if (ImGui::Button("Cancel fit")) worker_->CancelFit();
  } else {
    ImGui::BeginDisabled(!view_.has_session);
    if (ImGui::Button("Fit")) worker_->Post({Command::Kind::kFit});
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Place the template in the shape by itself: turns, scales, lifts and shifts\n"
                        "are tried from the template's own start and the best valid fit is kept\n"
                        "(the user's drags are replaced; Undo brings them back).");
  }
  if (!view_.fit_message.empty()) ImGui::TextWrapped("%s", view_.fit_message.c_str());
  bool paused = view_.is_paused;
  if (ImGui::Checkbox("Pause optimisation", &paused)) {
    Command c{Command::Kind::kPause};
    c.value = paused ? 1 : 0;
    worker_->Post(c);
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("While paused, drags place user constraints without solving;\nresuming solves with all of them.");

  if (ImGui::CollapsingHeader("Fabrication", ImGuiTreeNodeFlags_DefaultOpen) && view_.has_session) {
    if (fabrication_seen_ != view_.version && !ImGui::IsAnyItemActive()) {
      fabrication_edit_ = view_.fabrication;
      fabrication_seen_ = view_.version;
    }
    bool apply = false;
    ImGui::InputDouble("shell d_O (mm)", &fabrication_edit_.shell_thickness, 0.1, 0.5, "%.2f");
    apply |= ImGui::IsItemDeactivatedAfterEdit();
    ImGui::InputDouble("gap d_gap (mm)", &fabrication_edit_.min_gap, 0.1, 0.5, "%.2f");
    apply |= ImGui::IsItemDeactivatedAfterEdit();
    ImGui::InputDouble("minimum teeth", &fabrication_edit_.min_teeth, 1, 5, "%.0f");
    apply |= ImGui::IsItemDeactivatedAfterEdit();
    if (apply) {
      Command c{Command::Kind::kFabrication};
      c.fabrication = fabrication_edit_;
      worker_->Post(c);
    }
  }

  if (ImGui::CollapsingHeader("Shape", ImGuiTreeNodeFlags_DefaultOpen) && view_.has_session) {
    ImGui::SliderFloat("opacity", &options_.shape_opacity, 0.f, 1.f, "%.2f");
    bool apply = false;
    if (!ImGui::IsAnyItemActive())  // follow undo, redo and loaded sessions
      for (int k = 0; k < 3; ++k) shape_scale_[k] = static_cast<float>(view_.shape_edit.scale[k]);
    ImGui::DragFloat3("scale x y z", shape_scale_, 0.005f, 0.1f, 10.f, "%.3f");
    // While the value moves, each change is solved as a preview (in the loaded shape's field read
    // through the edit, milliseconds); mouse-up makes it an edit that undo knows, with its own field.
    const bool released = ImGui::IsItemDeactivatedAfterEdit();
    const bool preview = !released && ImGui::IsItemEdited() && ImGui::IsItemActive();
    apply |= released || preview;
    const char* axes[] = {"x", "y", "z"};
    ImGui::Combo("stretch axis", &slab_axis_, axes, 3);
    ImGui::DragFloat("cut at (mm)", &slab_cut_, 0.5f);
    ImGui::DragFloat("stretch by (mm)", &slab_amount_, 0.5f);
    ShapeEdit edit = view_.shape_edit;
    if (ImGui::Button("Add slab stretch")) {
      edit.slabs.push_back({slab_axis_, slab_cut_, slab_amount_});
      apply = true;
    }
    ImGui::SameLine();
    if (ImGui::Button("Reset shape")) {
      edit = ShapeEdit();
      for (float& s : shape_scale_) s = 1;
      apply = true;
    }
    for (size_t i = 0; i < view_.shape_edit.slabs.size(); ++i) {
      const auto& s = view_.shape_edit.slabs[i];
      ImGui::Text("stretch %zu: %s beyond %.1f mm by %.1f mm", i + 1, axes[s.axis], s.cut_mm, s.amount_mm);
    }
    // The segmentation's moving parts, in the tints the viewport draws them in.
    const DisplayLevel* shown =
        view_.display_levels && shown_level_ < view_.display_levels->size() ? &(*view_.display_levels)[shown_level_] : nullptr;
    for (size_t p = 0; shown && p < view_.part_names.size() && p < shown->parts.size(); ++p) {
      Eigen::Vector4f t = PartTint(static_cast<int>(p));
      ImGui::TextColored(ImVec4(t[0], t[1], t[2], 1), "part %s: %zu faces shown", view_.part_names[p].c_str(),
                         shown->parts[p].triangles.size());
    }
    if (apply) {
      edit.scale = Eigen::Vector3d(shape_scale_[0], shape_scale_[1], shape_scale_[2]);
      Command c{Command::Kind::kShapeEdit};
      c.shape_edit = edit;
      c.value = preview ? 1 : 0;
      worker_->Post(c);
    }
  }

  if (ImGui::CollapsingHeader("User constraints", ImGuiTreeNodeFlags_DefaultOpen) && view_.mechanism) {
    if (view_.design.user.empty()) ImGui::TextDisabled("drag a part to place it; right-click a blue part to free it");
    for (const auto& u : view_.design.user) {
      ImGui::PushID(u.component);
      const std::string& id = view_.mechanism->components[u.component].id;
      ImGui::TextColored(kBlue, "%s", id.c_str());
      ImGui::SameLine(140);
      float priority = static_cast<float>(u.priority);
      ImGui::SetNextItemWidth(120);
      ImGui::SliderFloat("##priority", &priority, 0.05f, 20.f, "priority %.2f", ImGuiSliderFlags_Logarithmic);
      if (ImGui::IsItemDeactivatedAfterEdit()) {
        Command c{Command::Kind::kEdit};
        c.edit.kind = Edit::Kind::kPriority;
        c.edit.component = u.component;
        c.edit.value = priority;
        worker_->Post(c);
      }
      ImGui::SameLine();
      if (ImGui::SmallButton("free")) {
        Command c{Command::Kind::kEdit};
        c.edit.kind = Edit::Kind::kRemoveUserConstraint;
        c.edit.component = u.component;
        worker_->Post(c);
      }
      ImGui::PopID();
    }
  }

  if (ImGui::CollapsingHeader("Solver", ImGuiTreeNodeFlags_DefaultOpen) && view_.has_session) {
    const StepReport& r = view_.last_report;
    ImGui::Text("last: %s", view_.last_action.c_str());
    ImGui::Text("%.2f ms, %d iterations, %d halvings", r.milliseconds, r.iterations, r.halvings);
    ImGui::TextColored(view_.max_hard_residual <= view_.hard_tolerance_mm ? kGreen : kRed, "max hard residual %.2e mm", view_.max_hard_residual);
    ImGui::TextColored(view_.containment_ok ? kGreen : kRed, "containment %s, margin %.3f mm (Embree)",
                       view_.containment_ok ? "ok" : "violated", view_.min_margin);
    if (view_.has_outside)
      ImGui::TextColored(view_.outside_ok ? kGreen : kRed, "outside parts %s, margin %.3f mm (Embree)",
                         view_.outside_ok ? "clear" : "not clear", view_.outside_margin);
    if (!view_.verdict_message.empty()) ColoredWrappedText(kRed, view_.verdict_message);
    std::vector<double> steps = worker_->step_milliseconds();
    if (!steps.empty()) ImGui::Text("drag steps: %zu, median %.2f ms", steps.size(), Median(steps));
    // The median work of the last 30 frames in whole ms: a figure that changes with every frame
    // would make the panels' draw lists differ every frame, and the UI layer draw them again.
    const size_t recent = std::min<size_t>(frame_work_ms_.size(), 30);
    const std::vector<double> last(frame_work_ms_.end() - recent, frame_work_ms_.end());
    ImGui::Text("frame work %.0f ms", last.empty() ? 0.0 : Median(last));
    if (view_.is_busy) ImGui::TextColored(kBlue, "solving...");
  }
  ImGui::TextDisabled("drag: move part (Ctrl: along its axis)\nempty space: orbit, Shift/middle: pan, wheel: zoom\n"
                      "F: frame all, R: reset view, Ctrl+Z / Ctrl+Shift+Z");
  ImGui::End();
}

void Editor::DrawConstraintPanel() {
  BeginFixedPanel("Constraints", layout_.right_panel, ImGuiWindowFlags_NoCollapse);
  ImGui::Checkbox("only violated", &show_only_violated_);
  std::vector<int> rows;
  for (size_t i = 0; i < view_.terms.size(); ++i)
    if (!show_only_violated_ || view_.terms[i].is_violated) rows.push_back(static_cast<int>(i));
  ImGui::Text("%zu terms, %zu shown", view_.terms.size(), rows.size());
  if (ImGui::BeginTable("terms", 2, ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
    ImGui::TableSetupColumn("constraint", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("residual", ImGuiTableColumnFlags_WidthFixed, 80);
    ImGui::TableHeadersRow();
    ImGuiListClipper clipper;
    clipper.Begin(static_cast<int>(rows.size()));
    while (clipper.Step())
      for (int k = clipper.DisplayStart; k < clipper.DisplayEnd; ++k) {
        const TermRow& t = view_.terms[rows[k]];
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::PushID(rows[k]);
        if (t.is_violated) ImGui::PushStyleColor(ImGuiCol_Text, kRed);
        bool is_selected = !t.components.empty() && t.components.front() == selected_;
        if (ImGui::Selectable(t.name.c_str(), is_selected) && !t.components.empty()) selected_ = t.components.front();
        ImGui::TableSetColumnIndex(1);
        ImGui::Text("%.1e", t.residual);
        if (t.is_violated) ImGui::PopStyleColor();
        ImGui::PopID();
      }
    ImGui::EndTable();
  }
  ImGui::End();
}

const DriverRun* Editor::ShownRun() const {
  if (!show_motion_ || !view_.simulation || !view_.simulated_design || !view_.mechanism) return nullptr;
  if (motion_run_ < 0 || motion_run_ >= static_cast<int>(view_.simulation->runs.size())) return nullptr;
  // A simulation of another design (an edit came since) is not shown as if it were this one's.
  const Design& a = *view_.simulated_design;
  if (a.parts.size() != view_.design.parts.size()) return nullptr;
  for (size_t i = 0; i < a.parts.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (a.parts[i].x[k] != view_.design.parts[i].x[k]) return nullptr;
  const DriverRun& run = view_.simulation->runs[motion_run_];
  if (motion_sample_ < 0 || motion_sample_ >= static_cast<int>(run.inputs.size())) return nullptr;
  return &run;
}

// Forward simulation (paper 6.3) from the editor: run it, then scrub or play the motion with the
// trajectories drawn, and see the worst clearance and any lock-up.
void Editor::DrawMotionPanel() {
  if (!view_.has_session) return;
  ImGui::SetNextWindowPos(ImVec2(layout_.viewport.x + 10, 10), ImGuiCond_Once);
  ImGui::SetNextWindowSize(ImVec2(300, 0), ImGuiCond_Always);
  ImGui::Begin("Motion", nullptr, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysAutoResize);
  if (ImGui::Button("Simulate")) worker_->Post({Command::Kind::kSimulate});
  if (view_.simulation_version != motion_seen_) {
    motion_seen_ = view_.simulation_version;
    show_motion_ = true;
    motion_run_ = 0;
    motion_sample_ = 0;
  }
  const DriverRun* run = ShownRun();
  if (view_.simulation && !run && show_motion_) ImGui::TextDisabled("the design changed since: simulate again");
  if (run) {
    ImGui::SameLine();
    ImGui::Checkbox("show", &show_motion_);
    ImGui::SameLine();
    ImGui::Checkbox("play", &play_motion_);
    std::vector<const char*> names;
    for (const auto& r : view_.simulation->runs) names.push_back(r.component.c_str());
    ImGui::Combo("driver", &motion_run_, names.data(), static_cast<int>(names.size()));
    int last = static_cast<int>(run->inputs.size()) - 1;
    ImGui::SliderInt("sample", &motion_sample_, 0, last);
    ImGui::Text("input %.1f deg", run->inputs[motion_sample_] * 180 / M_PI);
    bool clear = run->worst_clearance_mm >= view_.simulation->d_gap;
    ImGui::TextColored(clear ? kGreen : kRed, "worst clearance %.3f mm at sample %d\n(%s / %s; d_gap %.2f)",
                       run->worst_clearance_mm, run->worst_sample, run->worst_a.c_str(), run->worst_b.c_str(),
                       view_.simulation->d_gap);
    if (ImGui::SmallButton("go to worst")) motion_sample_ = std::max(0, run->worst_sample);
    for (const auto& e : run->lockups) ImGui::TextColored(kRed, "lock-up at sample %d: %s", e.sample, e.what.c_str());
    if (!run->branch_changes.empty()) ImGui::TextColored(kRed, "%zu branch changes", run->branch_changes.size());
  } else if (!show_motion_ && view_.simulation) {
    ImGui::SameLine();
    ImGui::Checkbox("show", &show_motion_);
  }
  ImGui::End();
}

// Printable parts (paper Section 7) from the editor: cogform export on the worker thread, with its
// progress, a cancel button, and the cutaways and fixations shown in the viewport.
void Editor::PostExport(const std::string& folder) {
  if (view_.mechanism && !HasWholeTeeth(*view_.mechanism, view_.design)) {
    Command round{Command::Kind::kEdit};
    round.edit.kind = Edit::Kind::kRoundTeeth;
    worker_->Post(round);
  }
  Command c{Command::Kind::kExport};
  c.path = folder;
  c.fab.voxel_mm = std::max(0.0f, export_voxel_);
  c.fab.solid = export_solid_;
  c.fab.cache_dir = options_.cache_dir;
  worker_->Post(c);
}

void Editor::DrawExportPanel() {
  if (!view_.has_session) return;
  ImGui::SetNextWindowPos(ImVec2(layout_.viewport.x + 10, 400), ImGuiCond_Once);
  ImGui::SetNextWindowSize(ImVec2(300, 0), ImGuiCond_Always);
  ImGui::Begin("Export", nullptr, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::InputText("folder", export_buf_, sizeof export_buf_);
  ImGui::InputFloat("voxel mm (0: auto)", &export_voxel_, 0.05f, 0.1f, "%.2f");
  ImGui::Checkbox("solid body", &export_solid_);
  if (view_.is_exporting) {
    ImGui::ProgressBar(static_cast<float>(view_.export_fraction), ImVec2(-1, 0), view_.export_stage.c_str());
    if (ImGui::Button("Cancel")) worker_->CancelExport();
  } else if (ImGui::Button("Export")) {
    PostExport(export_buf_);
  }
  if (const auto& r = view_.export_result) {
    ImGui::Checkbox("show cutaways and fixations", &show_export_);
    ImGui::TextColored(r->is_ok ? kGreen : kRed, "%s", r->summary.c_str());
    for (const auto& f : r->failures) ColoredWrappedText(kRed, f);
    if (ImGui::TreeNode("parts and notes")) {
      for (const auto& p : r->parts) ImGui::BulletText("%s", p.c_str());
      for (const auto& n : r->notes) ImGui::TextWrapped("%s", n.c_str());
      ImGui::TreePop();
    }
  }
  ImGui::End();
}

void Editor::DrawStatusBar() {
  BeginFixedPanel("status", layout_.status_bar, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings);
  const std::string text = StatusText(view_);
  ImGui::TextColored(view_.message_is_error ? kRed : ImVec4(0.15f, 0.15f, 0.15f, 1), "%s", text.c_str());
  ImGui::End();
}

}  // namespace cogform::gui
