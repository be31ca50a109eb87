#include "sim/front_end_common.h"

#include "core/option_check.h"

namespace diffloc {

bool FrontEndCommon::IsValid(std::string* error) const {
  const OptionCheck c(error);
  return c.Positive("hop_s", hop_s) && c.InRange("max_directions", max_directions, 1, 32) &&
         c.InRange("noise_level_db", noise_level_db, -50, 150);
}

}  // namespace diffloc
