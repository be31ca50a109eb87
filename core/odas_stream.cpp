#include "core/odas_stream.h"

#include <cctype>
#include <utility>
#include <vector>

#include "core/error.h"

namespace diffloc {

OdasStreamParser::OdasStreamParser(std::string origin, OdasReadOptions options, HopSink on_hop,
                                   WarningSink on_warning)
    : origin_(std::move(origin)),
      options_(options),
      on_hop_(std::move(on_hop)),
      on_warning_(std::move(on_warning)) {}

void OdasStreamParser::Skip(const std::string& why) {
  ++skipped_;
  on_warning_(origin_ + ": byte " + std::to_string(object_start_) + ": " + why);
}

void OdasStreamParser::Feed(std::string_view bytes) {
  for (const char c : bytes) {
    const std::size_t at = offset_++;
    const bool space = std::isspace(static_cast<unsigned char>(c)) != 0;
    if (depth_ == 0) {
      if (c == '{') {
        object_.assign(1, c);
        object_start_ = at;
        depth_ = 1;
        last_open_ = 0;
        after_open_ = true;
        junk_ = false;
      } else if (!space && c != ',' && c != '[' && c != ']') {
        if (!junk_) {
          ++skipped_;
          on_warning_(origin_ + ": byte " + std::to_string(at) +
                      ": text outside a JSON object, skipped up to the next '{'");
        }
        junk_ = true;
      }
      continue;
    }
    object_.push_back(c);
    if (in_string_) {
      if (escape_) {
        escape_ = false;
      } else if (c == '\\') {
        escape_ = true;
      } else if (c == '"') {
        in_string_ = false;
        // A new object's first key inside an unfinished one: the writer started again.
        if (key_after_open_ && depth_ >= 2 &&
            std::string_view(object_).substr(key_start_) == "\"timeStamp\"") {
          const std::size_t restart = object_start_ + last_open_;
          Skip("an object cut off at byte " + std::to_string(restart) + " by a new one, skipped");
          object_.erase(0, last_open_);
          object_start_ = restart;
          depth_ = 1;
          last_open_ = 0;
        }
        key_after_open_ = false;
      }
      continue;
    }
    if (c == '"') {
      in_string_ = true;
      key_after_open_ = after_open_;
      key_start_ = object_.size() - 1;
      after_open_ = false;
    } else if (c == '{') {
      ++depth_;
      last_open_ = object_.size() - 1;
      after_open_ = true;
    } else if (c == '}') {
      after_open_ = false;
      if (--depth_ == 0) Complete();
    } else if (!space) {
      after_open_ = false;
    }
  }
}

void OdasStreamParser::Complete() {
  std::vector<OdasHop> hops;
  try {
    hops = ParseOdasSsl(
        object_, origin_ + " (object at byte " + std::to_string(object_start_) + ")", options_);
  } catch (const InputError& e) {
    Skip(std::string("skipped: ") + e.what());
    object_.clear();
    return;
  }
  object_.clear();
  for (const OdasHop& hop : hops) {
    if (hop.time_stamp < last_time_stamp_) {
      Skip("timeStamp " + std::to_string(hop.time_stamp) + " after " +
           std::to_string(last_time_stamp_) + " goes backwards, skipped");
      continue;
    }
    last_time_stamp_ = hop.time_stamp;
    ++used_;
    on_hop_(hop);
  }
}

void OdasStreamParser::End() {
  if (depth_ > 0) Skip("the stream ended inside this object, skipped");
  object_.clear();
  depth_ = 0;
  in_string_ = escape_ = after_open_ = key_after_open_ = junk_ = false;
}

}  // namespace diffloc
