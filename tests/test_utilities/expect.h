#pragma once
// Shared test helpers: matrix comparison with tolerance and "throws with a message containing".

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/Core>

#include "cfplan/core/error.h"

/// Expects `statement` to throw cfplan::InputError whose message contains `substring`.
#define CFPLAN_EXPECT_THROWS_MESSAGE(statement, substring)                        \
  do {                                                                            \
    bool cfplan_threw = false;                                                    \
    try {                                                                         \
      statement;                                                                  \
    } catch (const ::cfplan::InputError& e) {                                     \
      cfplan_threw = true;                                                        \
      EXPECT_THAT(std::string(e.what()), ::testing::HasSubstr(substring));        \
    }                                                                             \
    EXPECT_TRUE(cfplan_threw) << "expected cfplan::InputError from: " #statement; \
  } while (false)

namespace cfplan::testing {

/// True when two matrices agree elementwise within `tolerance` (absolute).
template <typename A, typename B>
::testing::AssertionResult MatricesNear(const Eigen::MatrixBase<A>& a,
                                        const Eigen::MatrixBase<B>& b, double tolerance) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    return ::testing::AssertionFailure()
           << "size " << a.rows() << "x" << a.cols() << " vs " << b.rows() << "x" << b.cols();
  }
  const double err = (a - b).cwiseAbs().maxCoeff();
  if (err <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max difference " << err << " > " << tolerance << "\n"
                                       << a << "\nvs\n"
                                       << b;
}

}  // namespace cfplan::testing
