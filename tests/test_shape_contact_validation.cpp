// ctest-label: validation
// The convex narrow phase on 10^4 random pairs of ellipsoids, blocky (m <= 10) and cylinder-like
// superquadrics (aspect ratios 0.3 to 1) in random orientations, against a brute-force global
// search over all directions (tests/ShapeContactReference.hpp): overlap and normal to 1e-6 of
// the size, touching or not decided alike, no pair unresolved. Then the same at 10:1 sizes.
#include "ShapeContactReference.hpp"

#include <gtest/gtest.h>

using namespace dem;

TEST(ShapeContactValidation, TenThousandRandomPairs) {
    const reference::PairBatch r = reference::compareRandomPairs(10000, 2024, 0.002, 1.0 / 3.0);
    reference::expectAgreement(r);
}

TEST(ShapeContactValidation, SizeRatioTenToOne) {
    const reference::PairBatch r = reference::compareRandomPairs(2000, 77, 0.005, 0.1);
    reference::expectAgreement(r);
}
