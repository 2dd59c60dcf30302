// Exit codes of `stride`: a ConfigError is bad input (2), anything else thrown is a bug (3) and
// says so; a command's own code passes through.

#include "exit_codes.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "stride/problem/config_error.hpp"

namespace {

using stride::apps::run_guarded;

TEST(ExitCodes, ACommandsOwnCodePassesThrough) {
  EXPECT_EQ(run_guarded([] { return 0; }),
            stride::apps::exit_status(stride::apps::ExitCode::kDone));
  EXPECT_EQ(run_guarded([] { return 1; }),
            stride::apps::exit_status(stride::apps::ExitCode::kFailed));
  EXPECT_EQ(run_guarded([] { return 130; }),
            stride::apps::exit_status(stride::apps::ExitCode::kInterrupted));
}

TEST(ExitCodes, AConfigErrorIsBadInputAndNamesTheKey) {
  ::testing::internal::CaptureStderr();
  const int code = run_guarded(
      []() -> int { throw stride::problem::ConfigError("problem.N", "-3", "an integer >= 2"); });
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, stride::apps::exit_status(stride::apps::ExitCode::kBadInput));
  EXPECT_NE(err.find("problem.N"), std::string::npos) << err;
  EXPECT_EQ(err.find("internal error"), std::string::npos) << err;
}

TEST(ExitCodes, AnyOtherExceptionIsAnInternalErrorThatSaysItIsABug) {
  ::testing::internal::CaptureStderr();
  int code = run_guarded([]() -> int { throw std::logic_error("index 7 past 3"); });
  std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, stride::apps::exit_status(stride::apps::ExitCode::kInternalError));
  EXPECT_NE(err.find("internal error: index 7 past 3"), std::string::npos) << err;
  EXPECT_NE(err.find("bug in stride"), std::string::npos) << err;

  ::testing::internal::CaptureStderr();
  code = run_guarded([]() -> int { throw 42; });
  err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, stride::apps::exit_status(stride::apps::ExitCode::kInternalError));
  EXPECT_NE(err.find("bug"), std::string::npos) << err;
}

}  // namespace
