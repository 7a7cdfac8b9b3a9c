// The generator's state: saved and restored, the stream goes on as if never stopped.

#include "mog/model/rng.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

namespace mog::model {
namespace {

TEST(Rng, ARestoredStateContinuesTheStream) {
  Rng a(42);
  for (int k = 0; k < 17; ++k) a.next();
  Rng b = Rng::from_state(a.state());
  for (int k = 0; k < 100; ++k) EXPECT_EQ(a.next(), b.next());
  EXPECT_EQ(a.state(), b.state());
  // a seed's state is its stream's start
  EXPECT_EQ(Rng::from_state(Rng(7).state()).next(), Rng(7).next());
}

TEST(Rng, TheAllZeroStateIsRefused) { EXPECT_THROW(Rng::from_state({}), std::invalid_argument); }

}  // namespace
}  // namespace mog::model
