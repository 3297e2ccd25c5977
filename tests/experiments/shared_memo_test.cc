// The memo the workers share (experiments/episode/src/shared_memo.h): each value computed once, what
// later lookups get, not waiting for a value in flight, the memory budget, and failures.
#include "shared_memo.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <thread>

namespace furrow::episode {
namespace {

const auto kSame = [](int v) { return v; };

TEST(SharedMemo, ComputesEachKeyOnceAndLaterLookupsGetTheStoredValue) {
  SharedMemo<int> memo;
  int calls = 0;
  const auto compute = [&] { return ++calls * 10; };
  const auto halve = [](int v) { return v / 2; };
  EXPECT_EQ(memo.get("a", compute, halve), 10) << "the computing caller gets the value itself";
  EXPECT_EQ(memo.get("a", compute, halve), 5) << "later callers get what was stored";
  EXPECT_EQ(memo.get("b", compute, halve), 20);
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(memo.get(std::string("a\0", 2), compute, halve), 30) << "keys are bytes, not C strings";
}

TEST(SharedMemo, WithoutWaitingAValueInFlightIsNothingThenTheValueOnceDone) {
  SharedMemo<int> memo;
  std::promise<void> started, release;
  std::thread computing([&] {
    memo.get("k", [&] {
      started.set_value();
      release.get_future().wait();
      return 7;
    }, kSame);
  });
  started.get_future().wait();
  int calls = 0;
  EXPECT_FALSE(memo.get("k", [&] { return ++calls; }, kSame, false).has_value());
  release.set_value();
  computing.join();
  EXPECT_EQ(memo.get("k", [&] { return ++calls; }, kSame, false), 7);
  EXPECT_EQ(calls, 0) << "the value in flight is never computed twice";
}

TEST(SharedMemo, DropsTheLeastRecentlyUsedValuesOverItsBudget) {
  SharedMemo<int> memo(3, [](int) { return std::size_t{1}; });
  int calls = 0;
  const auto compute = [&] { return ++calls; };
  for (const char* key : {"a", "b", "c"}) memo.get(key, compute, kSame);
  memo.get("a", compute, kSame);  // a is now the most recent
  memo.get("d", compute, kSame);  // over budget: b goes
  EXPECT_EQ(calls, 4);
  EXPECT_EQ(memo.get("a", compute, kSame), 1) << "kept";
  EXPECT_EQ(memo.get("c", compute, kSame), 3) << "kept";
  EXPECT_EQ(memo.get("b", compute, kSame), 5) << "dropped, so computed again";
  EXPECT_EQ(calls, 5);
}

TEST(SharedMemo, AFailureReachesTheCallerAndEveryLaterLookup) {
  SharedMemo<int> memo;
  int calls = 0;
  const auto fail = [&]() -> int {
    ++calls;
    throw std::runtime_error("no value");
  };
  EXPECT_THROW(memo.get("k", fail, kSame), std::runtime_error);
  EXPECT_THROW(memo.get("k", fail, kSame), std::runtime_error);
  EXPECT_EQ(calls, 1) << "the same key fails the same way without trying again";
}

}  // namespace
}  // namespace furrow::episode
