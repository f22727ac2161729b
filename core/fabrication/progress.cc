#include "fabrication/progress.h"

namespace cogform {

bool Progress::Update(const std::string& stage, double fraction) const {
  if (cancelled_) return false;
  if (!callback_) return true;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!callback_(stage, fraction < 0 ? 0 : fraction > 1 ? 1 : fraction)) cancelled_ = true;
  return !cancelled_;
}

}  // namespace cogform
