// diffloc: ODAS SSL JSON read as a stream (DESIGN §5.3) — bytes as they arrive from a socket, a
// pipe or a growing file, cut into whole objects, each parsed as ParseOdasSsl parses a file.
// Faults in a stream are expected: what cannot be used is skipped with a warning naming its byte
// offset, and every whole object before and after it is used.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

#include "core/odas_reader.h"

namespace diffloc {

class OdasStreamParser {
 public:
  using HopSink = std::function<void(const OdasHop&)>;
  using WarningSink = std::function<void(const std::string&)>;

  // `origin` names the stream in warnings ("stdin", a path, "tcp://…").
  OdasStreamParser(std::string origin, OdasReadOptions options, HopSink on_hop,
                   WarningSink on_warning);

  // The next bytes of the stream. Each whole object is parsed and passed on as soon as its last
  // byte arrives. Skipped, with a warning: a malformed object, one whose time stamp goes
  // backwards, text between objects other than whitespace, commas and the brackets of an
  // enclosing array, and an object cut off where a new one begins (a writer that restarted: an
  // object whose first key is "timeStamp" inside an unfinished one starts afresh).
  void Feed(std::string_view bytes);
  // The stream (or one connection of it) ended: an unfinished object is skipped with a warning.
  // Feeding may go on (a new connection); byte offsets keep counting.
  void End();

  long long objects_used() const { return used_; }
  long long objects_skipped() const { return skipped_; }
  std::size_t bytes() const { return offset_; }

 private:
  void Complete();
  void Skip(const std::string& why);

  std::string origin_;
  OdasReadOptions options_;
  HopSink on_hop_;
  WarningSink on_warning_;
  std::size_t offset_ = 0;        // bytes fed so far
  std::string object_;            // the unfinished object's bytes, from its '{'
  std::size_t object_start_ = 0;  // its offset
  int depth_ = 0;
  bool in_string_ = false, escape_ = false;
  // Inside an object: where the latest '{' is in object_, whether only whitespace followed it,
  // and where the string that follows it starts (to catch a new object's "timeStamp" key).
  std::size_t last_open_ = 0, key_start_ = 0;
  bool after_open_ = false, key_after_open_ = false;
  bool junk_ = false;  // inside a run of text between objects (warned once per run)
  long long last_time_stamp_ = -1;
  long long used_ = 0, skipped_ = 0;
};

}  // namespace diffloc
