// LocalTangent: the per-local tangent storage of generated code.
#include "frontier/local_tangent.hpp"

#include <gtest/gtest.h>

namespace {

TEST(LocalTangent, StartsAtZeroInline) {
  frontier::LocalTangent<double> t(5);
  ASSERT_EQ(t.size(), 5);
  for (int i = 0; i < t.size(); ++i) EXPECT_EQ(t[i], 0.0);
}

TEST(LocalTangent, StartsAtZeroOnTheHeapBeyondInlineCapacity) {
  frontier::LocalTangent<double, 4> t(100);
  ASSERT_EQ(t.size(), 100);
  for (int i = 0; i < t.size(); ++i) EXPECT_EQ(t[i], 0.0);
  t[99] = 2.5;
  EXPECT_EQ(t.data()[99], 2.5);
}

TEST(LocalTangent, DataIsContiguousForPassingToRoutines) {
  frontier::LocalTangent<double> t(6);
  for (int i = 0; i < 6; ++i) t[i] = i;
  const double* p = t.data();
  for (int i = 0; i < 6; ++i) EXPECT_EQ(p[i], i);
}

TEST(LocalTangent, ZeroDirectionsIsValid) {
  frontier::LocalTangent<double> t(0);
  EXPECT_EQ(t.size(), 0);
}

}  // namespace
