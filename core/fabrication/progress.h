// Progress and cancellation of long fabrication steps (shape grid, cutaways, meshing, writing).
// A step reports its name and how far it is; the callback returning false asks every running step
// to stop, which then returns an error that Cancelled() recognises. Thread-safe: OpenVDB's tools
// call it from their worker threads through the interrupter adapter in fab_grid.cc.
#pragma once

#include <atomic>
#include <functional>
#include <mutex>
#include <string>

#include "util/result.h"

namespace cogform {

class Progress {
 public:
  // stage: what runs ("shape distance grid", "cutaway wheel_fl", ...); fraction in [0, 1].
  using Callback = std::function<bool(const std::string& stage, double fraction)>;
  Progress() = default;
  explicit Progress(Callback callback) : callback_(std::move(callback)) {}

  // False once cancelled (by the callback, or by Cancel()).
  bool Update(const std::string& stage, double fraction) const;
  void Cancel() const { cancelled_ = true; }
  bool cancelled() const { return cancelled_; }
  // The error a step returns when it stopped because it was asked to.
  static Error CancelledError() { return MakeError(kCancelledMessage); }
  static bool Cancelled(const Error& e) { return e.message == kCancelledMessage; }

 private:
  static constexpr const char* kCancelledMessage = "cancelled before it finished; nothing was written";
  Callback callback_;
  mutable std::mutex mutex_;
  mutable std::atomic<bool> cancelled_{false};
};

}  // namespace cogform
