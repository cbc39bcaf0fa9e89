// The parallel stable radix sort behind the Morton order.
#include "pipeline/radix_sort.hpp"
#include "pipeline/thread_count.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace sharplines::detail {
namespace {

struct Item {
  std::uint64_t key;
  std::uint32_t position;  // where it started: equal keys must keep this order
  bool operator==(const Item&) const = default;
};

std::vector<Item> random_items(std::size_t n, int key_bits, std::uint64_t distinct, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::uint64_t> values(distinct);
  const std::uint64_t mask = key_bits == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << key_bits) - 1;
  for (auto& v : values) v = rng() & mask;
  std::vector<Item> items(n);
  for (std::size_t i = 0; i < n; ++i) items[i] = {values[rng() % distinct], static_cast<std::uint32_t>(i)};
  return items;
}

TEST(StableRadixSort, MatchesStableSortForAnyThreadCountAndKeyWidth) {
  for (int key_bits : {5, 11, 20, 32, 63}) {
    for (std::uint64_t distinct : {1ull, 7ull, 1000ull, 100000ull}) {
      SCOPED_TRACE(::testing::Message() << key_bits << " bits, " << distinct << " distinct keys");
      const std::vector<Item> input = random_items(30011, key_bits, distinct, static_cast<unsigned>(key_bits + distinct));
      std::vector<Item> expected = input;
      std::stable_sort(expected.begin(), expected.end(), [](const Item& a, const Item& b) { return a.key < b.key; });
      for (int threads : {1, 2, 3, 7}) {
        const ThreadCount count(threads);
        std::vector<Item> got = input;
        stable_radix_sort(got, key_bits, [](const Item& x) { return x.key; });
        ASSERT_EQ(got, expected) << threads << " threads";
      }
    }
  }
}

TEST(StableRadixSort, EmptyAndSingleItemsStayAsTheyAre) {
  std::vector<Item> none;
  stable_radix_sort(none, 32, [](const Item& x) { return x.key; });
  EXPECT_TRUE(none.empty());
  std::vector<Item> one{{42, 0}};
  stable_radix_sort(one, 32, [](const Item& x) { return x.key; });
  EXPECT_EQ(one, (std::vector<Item>{{42, 0}}));
}

}  // namespace
}  // namespace sharplines::detail
