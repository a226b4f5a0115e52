// Sampling in chains on threads (SampleOptions::chain_length, ::threads): the samples depend on
// the seed and the chain length, never on the thread count; each chain is the documented stream
// started from the seed pose; every sample is judged by identification.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cfplan/bench/paper_examples.h"
#include "cfplan/core/error.h"
#include "cfplan/core/validity.h"
#include "cfplan/sampling/contact_sampler.h"
#include "test_utilities/sampling_fixtures.h"

namespace cfplan {
namespace {

bool SamePoses(const std::vector<Eigen::Isometry3d>& a, const std::vector<Eigen::Isometry3d>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].matrix() != b[i].matrix()) return false;
  }
  return true;
}

SampleResult Draw(const PaperExample& e, SampleStrategy strategy, int count, int chain_length,
                  int threads, std::uint64_t seed) {
  SampleOptions request;
  request.cf = e.cf;
  request.seed_X_BA = e.seed_X_BA;
  request.count = count;
  request.strategy = strategy;
  request.chain_length = chain_length;
  request.threads = threads;
  RandomGenerator rng(seed);
  return SampleContacts(*e.pair, request, rng);
}

class SampleChains : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    examples_ = new std::vector<PaperExample>(PaperTable2Examples(CFPLAN_DATA_DIR));
  }
  static void TearDownTestSuite() { delete examples_; }
  // The first example whose name is `name`, e.g. "{f-f}".
  static const PaperExample& Example(const std::string& name) {
    for (const PaperExample& e : *examples_) {
      if (e.name == name) return e;
    }
    ADD_FAILURE() << "no paper example " << name;
    return examples_->front();
  }
  static std::vector<PaperExample>* examples_;
};

std::vector<PaperExample>* SampleChains::examples_ = nullptr;

TEST_F(SampleChains, EveryThreadCountGivesTheSameValidSamples) {
  for (const auto& [name, strategy] :
       {std::pair<std::string, SampleStrategy>{"{f-f}", SampleStrategy::kDirect},
        {"{v-f}", SampleStrategy::kDirect},
        {"{v-f, v-f}", SampleStrategy::kConverge},
        {"{e-f, f-e}", SampleStrategy::kResample}}) {
    const PaperExample& e = Example(name);
    const SampleResult one = Draw(e, strategy, 150, 16, 1, 11);
    ASSERT_EQ(one.status, SampleStatus::kOk) << name << ": " << one.message;
    ASSERT_EQ(one.samples.size(), 150u) << name;
    const sampling_testing::BatchVerdict verdict =
        sampling_testing::CheckBatch(*e.pair, e.cf, one.samples);
    EXPECT_EQ(verdict.invalid, 0) << name << ": " << verdict.first_failure;
    for (const int threads : {2, 3, 0}) {
      const SampleResult many = Draw(e, strategy, 150, 16, threads, 11);
      EXPECT_TRUE(SamePoses(one.samples, many.samples)) << name << ", " << threads << " threads";
      EXPECT_EQ(many.stats.tries, one.stats.tries) << name;
      EXPECT_EQ(many.stats.convergent_iterations_max, one.stats.convergent_iterations_max);
    }
    // Another seed, other samples.
    EXPECT_FALSE(SamePoses(one.samples, Draw(e, strategy, 150, 16, 2, 12).samples)) << name;
  }
}

// Chain c is a chain_length-0 request of its length, from the seed pose, with the generator
// seeded by SplitMix64(first draw of the caller's generator ^ c).
TEST_F(SampleChains, EachChainIsItsOwnStreamFromTheSeedPose) {
  const PaperExample& e = Example("{e-f}");
  const SampleResult chained = Draw(e, SampleStrategy::kDirect, 45, 20, 2, 5);
  ASSERT_EQ(chained.status, SampleStatus::kOk) << chained.message;
  ASSERT_EQ(chained.samples.size(), 45u);
  RandomGenerator caller(5);
  const std::uint64_t base = caller();
  for (int c = 0; c < 3; ++c) {
    const int length = c < 2 ? 20 : 5;
    SampleOptions request;
    request.cf = e.cf;
    request.seed_X_BA = e.seed_X_BA;
    request.count = length;
    RandomGenerator rng(SplitMix64(base ^ static_cast<std::uint64_t>(c)));
    const SampleResult alone = SampleContacts(*e.pair, request, rng);
    ASSERT_EQ(alone.status, SampleStatus::kOk) << alone.message;
    const std::vector<Eigen::Isometry3d> part(chained.samples.begin() + 20 * c,
                                              chained.samples.begin() + 20 * c + length);
    EXPECT_TRUE(SamePoses(part, alone.samples)) << "chain " << c;
  }
  // A request no longer than one chain is that one chain, drawn with the caller's generator.
  const SampleResult short_request = Draw(e, SampleStrategy::kDirect, 20, 20, 2, 5);
  const SampleResult one_chain = Draw(e, SampleStrategy::kDirect, 20, 0, 1, 5);
  EXPECT_TRUE(SamePoses(short_request.samples, one_chain.samples));
}

TEST_F(SampleChains, NegativeChainLengthOrThreadsAreRefused) {
  const PaperExample& e = Example("{f-f}");
  EXPECT_THROW(Draw(e, SampleStrategy::kDirect, 10, -1, 1, 0), InputError);
  EXPECT_THROW(Draw(e, SampleStrategy::kDirect, 10, 4, -2, 0), InputError);
}

}  // namespace
}  // namespace cfplan
