// Tests of the layer-sharing rule of the incline stress profiles, without YADE.
#include "layer_stress_kernel.h"

#include <gtest/gtest.h>

#include <vector>

namespace ls = layer_stress;

namespace {
std::vector<double> shares(double lo, double hi, int layers)
{
	std::vector<double> out(layers, 0.0);
	ls::branch_shares<double>(lo, hi, layers, [&](int j, double w) { out[j] += w; });
	return out;
}
} // namespace

TEST(LayerStress, BranchSharesAreTheFractionsOfItsHeightInEachLayer)
{
	// from 0.5 to 2.5 layers: a quarter, a half, a quarter
	const auto w = shares(0.5, 2.5, 4);
	EXPECT_NEAR(w[0], 0.25, 1e-12);
	EXPECT_NEAR(w[1], 0.5, 1e-12);
	EXPECT_NEAR(w[2], 0.25, 1e-12);
	EXPECT_NEAR(w[3], 0.0, 1e-12);
	EXPECT_EQ(shares(2.5, 0.5, 4), w); // either end first
}

TEST(LayerStress, HorizontalBranchBelongsToItsLayer)
{
	const auto w = shares(1.3, 1.3, 3);
	EXPECT_EQ(w[1], 1.0);
	EXPECT_EQ(w[0] + w[2], 0.0);
}

TEST(LayerStress, BranchLeavingTheLayersKeepsOnlyItsInsideShare)
{
	// from -0.5 (below layer 0: the base) to 0.5: half the branch is inside layer 0
	const auto w = shares(-0.5, 0.5, 2);
	EXPECT_NEAR(w[0], 0.5, 1e-12);
	EXPECT_EQ(ls::layer_of(-0.01, 2), -1);
	EXPECT_EQ(ls::layer_of(1.99, 2), 1);
	EXPECT_EQ(ls::layer_of(2.0, 2), -1);
}
