// pipeline.invalid_ttl / invalid_retries: how long the invalid frontier list's entries live.
#include <gtest/gtest.h>

#include "tmrrt/assigner/invalid_lifetimes.h"

namespace tmrrt::assigner {
namespace {

constexpr double kTtl = 60.;   // [s]
constexpr double kNear = 0.5;  // [m]

TEST(InvalidLifetimes, WithoutTtlEveryEntryStaysForGood) {
  InvalidLifetimes lives(0., 1, kNear);
  std::vector<Eigen::Vector2d> list{{1., 1.}};
  lives.update(list, 0.);
  lives.update(list, 1e6);
  ASSERT_EQ(list.size(), 1u);
  EXPECT_FALSE(lives.expires(0));
}

TEST(InvalidLifetimes, ARetriedSpotLivesTwiceAsLongThenStaysForGood) {
  InvalidLifetimes lives(kTtl, 1, kNear);
  std::vector<Eigen::Vector2d> list{{1., 1.}};
  lives.update(list, 0.);
  EXPECT_TRUE(lives.expires(0));
  lives.update(list, kTtl - 1.);
  EXPECT_EQ(list.size(), 1u);
  lives.update(list, kTtl + 1.);
  EXPECT_TRUE(list.empty());
  list.emplace_back(1.2, 1.);  // the same spot fails again: the first retry
  lives.update(list, 70.);
  lives.update(list, 70. + 2. * kTtl - 1.);
  ASSERT_EQ(list.size(), 1u);
  EXPECT_TRUE(lives.expires(0));
  lives.update(list, 70. + 2. * kTtl + 1.);
  EXPECT_TRUE(list.empty());
  list.emplace_back(1., 1.2);  // retries (1) used up
  lives.update(list, 300.);
  lives.update(list, 1e6);
  ASSERT_EQ(list.size(), 1u);
  EXPECT_FALSE(lives.expires(0));
}

// map_b seed 8 with the fault-tolerant rules: three robots sent to the same door timed out there
// within 25 s; counted as three strikes, the spot was listed for good at once and the system ended
// at 92.2 %.
TEST(InvalidLifetimes, FailingAgainWhileListedIsNoRetry) {
  InvalidLifetimes lives(kTtl, 1, kNear);
  std::vector<Eigen::Vector2d> list{{1., 1.}};
  lives.update(list, 0.);
  list.emplace_back(1.2, 1.);  // another robot's goal there fails while it is listed
  lives.update(list, 10.);
  list.emplace_back(1., 1.2);
  lives.update(list, 20.);
  ASSERT_EQ(list.size(), 3u);
  EXPECT_TRUE(lives.expires(2));
  lives.update(list, kTtl + 1.);  // all three end with the first entry
  EXPECT_TRUE(list.empty());
  list.emplace_back(1., 1.);  // the first retry: twice the TTL, not for good
  lives.update(list, 70.);
  ASSERT_EQ(list.size(), 1u);
  EXPECT_TRUE(lives.expires(0));
  lives.update(list, 70. + 2. * kTtl + 1.);
  EXPECT_TRUE(list.empty());
}

TEST(InvalidLifetimes, SpotsFarApartCountApart) {
  InvalidLifetimes lives(kTtl, 0, kNear);
  std::vector<Eigen::Vector2d> list{{1., 1.}, {3., 1.}};
  lives.update(list, 0.);
  EXPECT_TRUE(lives.expires(0));
  EXPECT_TRUE(lives.expires(1));
  lives.update(list, kTtl + 1.);
  EXPECT_TRUE(list.empty());
  list.emplace_back(1., 1.);  // retries 0: the second time stays for good
  lives.update(list, 100.);
  EXPECT_FALSE(lives.expires(0));
  lives.clear();
  list.clear();
  list.emplace_back(1., 1.);  // forgotten by clear()
  lives.update(list, 200.);
  EXPECT_TRUE(lives.expires(0));
}

}  // namespace
}  // namespace tmrrt::assigner
