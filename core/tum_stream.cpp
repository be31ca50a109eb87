#include "core/tum_stream.h"

#include <sstream>

#include "core/error.h"

namespace diffloc {

TumStreamParser::TumStreamParser(std::string origin, PoseSink on_pose, WarningSink on_warning)
    : origin_(std::move(origin)),
      on_pose_(std::move(on_pose)),
      on_warning_(std::move(on_warning)) {}

void TumStreamParser::Feed(std::string_view bytes) {
  for (const char c : bytes) {
    if (line_.empty() && !overlong_) line_start_ = offset_;
    ++offset_;
    if (c == '\n') {
      Complete();
      continue;
    }
    if (overlong_) continue;
    if (line_.size() >= kMaxLine) {
      overlong_ = true;
      ++skipped_;
      on_warning_(origin_ + ": line " + std::to_string(line_number_ + 1) + " (byte " +
                  std::to_string(line_start_) + "): longer than " + std::to_string(kMaxLine) +
                  " bytes; skipped");
      line_.clear();
      continue;
    }
    line_ += c;
  }
}

void TumStreamParser::End() {
  if (!line_.empty() || overlong_) Complete();
}

void TumStreamParser::Complete() {
  ++line_number_;
  const bool dropped = overlong_;
  overlong_ = false;
  std::string line;
  line.swap(line_);
  if (dropped) return;
  const std::string where = origin_ + ": line " + std::to_string(line_number_) + " (byte " +
                            std::to_string(line_start_) + "): ";
  std::optional<TimedPose> pose;
  try {
    pose = ParseTumLine(line, where);
    if (!pose) return;
    if (any_ && !(pose->t > last_t_)) {
      std::ostringstream msg;
      msg << where << "timestamp " << pose->t << " does not increase (the previous is " << last_t_
          << ")";
      throw InputError(msg.str());
    }
    any_ = true;
    last_t_ = pose->t;
  } catch (const InputError& e) {
    ++skipped_;
    on_warning_(std::string(e.what()) + "; skipped");
    return;
  }
  ++used_;
  on_pose_(*pose);
}

}  // namespace diffloc
