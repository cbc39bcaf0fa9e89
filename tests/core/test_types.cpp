// The shared types' own rules.
#include "sharplines/types.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

namespace sharplines {
namespace {

TEST(Adjacency, OffsetsAre32BitAndTheLimitIsChecked) {
  EXPECT_EQ(adjacency_offset(0), 0u);
  EXPECT_EQ(adjacency_offset(std::numeric_limits<std::uint32_t>::max()), std::numeric_limits<std::uint32_t>::max());
  EXPECT_THROW(adjacency_offset(std::uint64_t{1} << 32), std::length_error);
  Adjacency a;
  a.offsets = {0, 2, 2, 5};
  a.indices = {1, 2, 0, 1, 2};
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].size(), 2u);
  EXPECT_TRUE(a[1].empty());
  EXPECT_EQ(a[2][2], 2u);
}

}  // namespace
}  // namespace sharplines
