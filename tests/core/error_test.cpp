#include <gtest/gtest.h>

#include "core/error.h"

TEST(InputError, FormatsFileLineColumn) {
  htamp::InputError e({"domain.pddl", 12, 7}, "expected ')'");
  EXPECT_STREQ(e.what(), "domain.pddl:12:7: expected ')'");
  EXPECT_EQ(e.where().line, 12);
  EXPECT_EQ(e.message(), "expected ')'");
}

TEST(InputError, OmitsUnknownParts) {
  EXPECT_STREQ(htamp::InputError({"a.yaml", 3, 0}, "bad").what(), "a.yaml:3: bad");
  EXPECT_STREQ(htamp::InputError({"", 0, 0}, "bad").what(), "<input>: bad");
  EXPECT_STREQ(htamp::InputError("plain").what(), "plain");
}
