// Internal checks (core/check.h): on in Debug and the sanitizer build, a failed check aborts
// naming the condition; in Release the condition is not even evaluated.
#include "core/check.h"

#include <gtest/gtest.h>

namespace diffloc {
namespace {

#if !defined(NDEBUG) || defined(DIFFLOC_CHECKS)
TEST(Check, AFailedCheckAbortsNamingTheCondition) {
  DIFFLOC_ASSERT(1 + 1 == 2, "arithmetic");
  EXPECT_DEATH(DIFFLOC_ASSERT(1 + 1 == 3, "arithmetic"),
               "internal check failed at .*check_test.cpp:[0-9]+: 1 \\+ 1 == 3 \\(arithmetic\\)");
}
#else
TEST(Check, ReleaseBuildsDoNotEvaluateTheCondition) {
  int evaluated = 0;
  DIFFLOC_ASSERT(++evaluated > 100, "never evaluated");
  EXPECT_EQ(evaluated, 0);
}
#endif

}  // namespace
}  // namespace diffloc
