// diffloc: the array's poses read as a stream — TUM lines (`timestamp tx ty tz qx qy qz qw`) as
// they arrive from a socket, a pipe or a growing file (`diffloc live --pose-stream`), each parsed
// as ReadTumTrajectory parses a file's line. A line that cannot be used is skipped with a warning
// naming its line and byte offset; every whole line before and after it is used.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

#include "core/trajectory.h"

namespace diffloc {

class TumStreamParser {
 public:
  using PoseSink = std::function<void(const TimedPose&)>;
  using WarningSink = std::function<void(const std::string&)>;

  // `origin` names the stream in warnings ("stdin", a path, "tcp://…").
  TumStreamParser(std::string origin, PoseSink on_pose, WarningSink on_warning);

  // The next bytes. Each line is passed on as soon as its '\n' arrives. Skipped, with a warning:
  // a malformed line (ParseTumLine's message), one whose time does not increase, and a line longer
  // than kMaxLine bytes (dropped up to its end, so that memory stays bounded).
  void Feed(std::string_view bytes);
  // The stream (or one connection of it) ended: a last line without '\n' is parsed.
  void End();

  static constexpr std::size_t kMaxLine = 4096;

  long long poses_used() const { return used_; }
  long long lines_skipped() const { return skipped_; }
  std::size_t bytes() const { return offset_; }

 private:
  void Complete();

  std::string origin_;
  PoseSink on_pose_;
  WarningSink on_warning_;
  std::size_t offset_ = 0;      // bytes fed so far
  std::string line_;            // the unfinished line
  std::size_t line_start_ = 0;  // its offset
  long long line_number_ = 0;   // lines completed so far
  bool overlong_ = false;       // inside a line already warned about and dropped
  bool any_ = false;
  double last_t_ = 0;
  long long used_ = 0, skipped_ = 0;
};

}  // namespace diffloc
