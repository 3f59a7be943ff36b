#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "tmrrt/assigner/termination.h"

namespace tmrrt::assigner {
namespace {

TEST(Termination, DoneAfterSettleTimeWithoutFrontiers) {
  Termination t(5.0);
  EXPECT_FALSE(t.update(0.0, 3));
  EXPECT_FALSE(t.update(1.0, 0));  // the wait starts
  EXPECT_TRUE(t.waiting());
  EXPECT_DOUBLE_EQ(t.emptySince(), 1.0);
  EXPECT_FALSE(t.update(5.9, 0));
  EXPECT_TRUE(t.update(6.0, 0));
  EXPECT_TRUE(t.done());
}

TEST(Termination, AFrontierRestartsTheWait) {
  Termination t(5.0);
  t.update(0.0, 0);
  t.update(4.0, 1);
  EXPECT_FALSE(t.update(8.0, 0));
  EXPECT_FALSE(t.update(12.9, 0));
  EXPECT_TRUE(t.update(13.0, 0));
  t.reset();
  EXPECT_FALSE(t.done());
  EXPECT_FALSE(t.update(20.0, 0));
}

TEST(Termination, RefusesBadSettleTime) {
  EXPECT_THROW(Termination(-1.0), std::invalid_argument);
  EXPECT_THROW(Termination(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  Termination t(0.0);
  EXPECT_TRUE(t.update(3.0, 0));
}

}  // namespace
}  // namespace tmrrt::assigner
