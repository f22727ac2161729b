// Replays an edit script through the editor's own drag path (BeginDrag, DragTo, EndDrag), one
// drag target per frame like a mouse would, so that scripted runs exercise the window, the worker
// and the newest-target-wins queue exactly as a user does.
#include <cstdio>

#include "gui/script_player.h"

namespace cogform::gui {

void Editor::StepScript() {
  if (!script_) {
    if (!view_.mechanism) return;
    auto edits = LoadEditScript(options_.script_path, *view_.mechanism);
    script_ = std::make_unique<ScriptPlayer>();
    if (!edits) {
      std::fprintf(stderr, "cogform-gui: %s\n", edits.error().message.c_str());
      exit_code_ = 1;
      script_->phase = ScriptPlayer::Phase::kDone;
      Quit();
      return;
    }
    script_->edits = std::move(*edits);
  }
  ScriptPlayer& s = *script_;
  bool artefacts = !options_.artefact_dir.empty() && s.drags_done == 0;
  auto artefact = [&](const char* name) { capture_path_ = options_.artefact_dir + "/" + name; };
  s.frames_in_phase++;
  switch (s.phase) {
    case ScriptPlayer::Phase::kDone:
      return;
    case ScriptPlayer::Phase::kWaitIdle: {
      if (view_.is_busy) return;
      if (s.sticky_pending) {
        s.sticky_pending = false;
        artefact("sticky.png");  // the released part in blue with its user constraint
        return;
      }
      if (s.next == s.edits.size()) {
        s.phase = ScriptPlayer::Phase::kDone;
        forced_hover_ = -1;
        if (options_.exit_after_script) Quit();
        return;
      }
      const Edit& e = s.edits[s.next];
      if (e.kind == Edit::Kind::kDrag) {
        forced_hover_ = e.component;
        s.phase = ScriptPlayer::Phase::kHover;
        s.frames_in_phase = 0;
        return;
      }
      // A shape edit goes the way the shape panel's does (the viewport redraws the new shape).
      Command c{e.kind == Edit::Kind::kShape ? Command::Kind::kShapeEdit : Command::Kind::kEdit};
      c.edit = e;
      c.shape_edit = e.shape;
      worker_->Post(c);
      s.next++;
      return;
    }
    case ScriptPlayer::Phase::kHover: {
      // Two frames hovered (drawn red) before the press, as a pointer would.
      if (s.frames_in_phase == 1 && artefacts) artefact("hover.png");
      if (s.frames_in_phase < 3) return;
      const Edit& e = s.edits[s.next];
      s.start = view_.design.position(e.component);
      BeginDrag(e.component, s.start, false);
      s.phase = ScriptPlayer::Phase::kMove;
      s.step = 0;
      return;
    }
    case ScriptPlayer::Phase::kMove: {
      // Each target waits for the last one's step: the worker lets a newer target replace one
      // not yet started (a pointer's drag), which would make a script's result depend on the
      // machine's load; waiting makes it the edit script's, step for step, as the CLI plays it.
      if (view_.is_busy) return;
      const Edit& e = s.edits[s.next];
      if (s.step < e.path.size()) {
        DragTo(e.Target(s.step++, s.start));
        if (artefacts && s.step == (e.path.size() + 1) / 2) artefact("drag.png");
        return;
      }
      if (e.release) {
        EndDrag();
        s.sticky_pending = artefacts;
      } else {
        dragging_ = -1;
      }
      forced_hover_ = -1;
      s.drags_done++;
      s.next++;
      s.phase = ScriptPlayer::Phase::kWaitIdle;
      return;
    }
  }
}

}  // namespace cogform::gui
