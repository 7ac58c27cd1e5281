#include <gtest/gtest.h>

#include <set>
#include <string>

#include "ehsa/core/status.hpp"
#include "ehsa/link/frames.hpp"

using ehsa::core::Status;

// Every code has its own readable name: messages and logs can say what went wrong.
TEST(StatusTest, EveryCodeHasADistinctName) {
  std::set<std::string> names;
  for (int i = 0; i <= static_cast<int>(Status::kEmpty); ++i) {
    const std::string n = ehsa::core::to_string(static_cast<Status>(i));
    EXPECT_FALSE(n.empty());
    EXPECT_NE(n, "unknown") << "code " << i;
    names.insert(n);
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(Status::kEmpty) + 1);
  EXPECT_STREQ(ehsa::core::to_string(static_cast<Status>(200)), "unknown");
  EXPECT_TRUE(ehsa::core::ok(Status::kOk));
  EXPECT_FALSE(ehsa::core::ok(Status::kNotFinite));
}

TEST(StatusTest, EveryFrameDecodeStatusHasADistinctName) {
  using ehsa::link::DecodeStatus;
  std::set<std::string> names;
  for (std::size_t i = 0; i < ehsa::link::kDecodeStatusCount; ++i) {
    const std::string n = ehsa::link::to_string(static_cast<DecodeStatus>(i));
    EXPECT_NE(n, "unknown") << "code " << i;
    names.insert(n);
  }
  EXPECT_EQ(names.size(), ehsa::link::kDecodeStatusCount);
  EXPECT_STREQ(ehsa::link::to_string(DecodeStatus::kCount), "unknown");
}
