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

TEST(Quoted, ShortTokensAreQuotedWhole) {
  EXPECT_EQ(htamp::quoted("tray"), "'tray'");
  EXPECT_EQ(htamp::quoted(""), "''");
  EXPECT_EQ(htamp::quoted(std::string(htamp::kQuoteLimit, 'x')), "'" + std::string(htamp::kQuoteLimit, 'x') + "'");
}

TEST(Quoted, AMegabyteTokenIsCutToABoundedPrefixWithItsLength) {
  const std::string token(1 << 20, 'a');
  const std::string q = htamp::quoted(token);
  EXPECT_LE(q.size(), htamp::kQuoteLimit + 32);
  EXPECT_EQ(q, "'" + std::string(htamp::kQuoteLimit, 'a') + "...' (1048576 bytes)");
}
