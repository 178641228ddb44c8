// Exit codes of exceptions that reach main: 2 is bad input only; anything else is an internal error (4).
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "core/error.h"

namespace htamp::cli {
namespace {

TEST(ExitStatus, InputErrorIsBadInputWithItsLocation) {
  std::ostringstream err;
  const int code = report_exception(std::make_exception_ptr(InputError({"p.yaml", 3, 5}, "mass must be positive")), err);
  EXPECT_EQ(code, kBadInput);
  EXPECT_EQ(code, 2);
  EXPECT_EQ(err.str(), "htamp: error: p.yaml:3:5: mass must be positive\n");
}

TEST(ExitStatus, OtherExceptionsAreInternalErrorsWithTheirMessage) {
  std::ostringstream err;
  EXPECT_EQ(report_exception(std::make_exception_ptr(std::logic_error("slot table out of step")), err), 4);
  EXPECT_EQ(err.str(), "htamp: internal error: slot table out of step\n");
  std::ostringstream err2;
  EXPECT_EQ(report_exception(std::make_exception_ptr(std::bad_alloc()), err2), kInternalError);
  EXPECT_NE(err2.str().find("internal error"), std::string::npos);
  std::ostringstream err3;
  EXPECT_EQ(report_exception(std::make_exception_ptr(42), err3), kInternalError);
}

}  // namespace
}  // namespace htamp::cli
