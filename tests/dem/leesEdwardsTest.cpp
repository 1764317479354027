// Lees-Edwards images: separation, relative velocity and wrapping.
#include "leesEdwardsBox.hpp"

#include <gtest/gtest.h>

using namespace dem;

namespace {

LeesEdwardsBox shearedBox()
{
    LeesEdwardsBox box;
    box.length = {10.0, 8.0, 6.0};
    box.shearRate = 0.01;
    box.offset = 3.3;
    return box;
}

} // namespace

TEST(LeesEdwards, PairStraddlingTopFace)
{
    const LeesEdwardsBox box = shearedBox();
    // i just below the top face; j just above the bottom face, placed so that
    // its upper image (x + offset, z + Lz) sits at (2.1, 6.3).
    const Vec3 ri{2.0, 4.0, 5.8};
    const Vec3 rj{2.1 - 3.3 + 10.0, 4.0, 0.3};
    int image = 0;
    const Vec3 r = separation(box, ri, rj, image);
    EXPECT_EQ(image, 1);
    EXPECT_NEAR(r.x, -0.1, 1e-12);
    EXPECT_NEAR(r.y, 0.0, 1e-12);
    EXPECT_NEAR(r.z, -0.5, 1e-12);
    // Both at rest in the lab: the image of j moves with +gamma_dot Lz.
    const Vec3 dv = relativeVelocity(box, {0, 0, 0}, {0, 0, 0}, image);
    EXPECT_NEAR(dv.x, -0.06, 1e-15);
    // Both on the streaming profile: relative velocity is gamma_dot * r_z.
    const Vec3 dvFlow = relativeVelocity(box, streamingVelocity(box, ri.z), streamingVelocity(box, rj.z), image);
    EXPECT_NEAR(dvFlow.x, box.shearRate * r.z, 1e-15);
    EXPECT_NEAR(dvFlow.z, 0.0, 1e-15);
    // Symmetric view from j.
    const Vec3 rji = separation(box, rj, ri, image);
    EXPECT_EQ(image, -1);
    EXPECT_NEAR(rji.x, 0.1, 1e-12);
    EXPECT_NEAR(rji.z, 0.5, 1e-12);
}

TEST(LeesEdwards, PairInsideBoxIgnoresOffset)
{
    const LeesEdwardsBox box = shearedBox();
    int image = 7;
    const Vec3 r = separation(box, {9.8, 0.2, 3.0}, {0.1, 7.9, 3.4}, image);
    EXPECT_EQ(image, 0);
    EXPECT_NEAR(r.x, -0.3, 1e-12);
    EXPECT_NEAR(r.y, 0.3, 1e-12);
    EXPECT_NEAR(r.z, -0.4, 1e-12);
}

TEST(LeesEdwards, CrossingTopFaceShiftsPositionAndVelocity)
{
    const LeesEdwardsBox box = shearedBox();
    Vec3 r{1.0, 2.0, 6.05};
    Vec3 v{0.06, 0.0, 0.01};
    wrapIntoBox(box, r, v);
    EXPECT_NEAR(r.z, 0.05, 1e-12);
    EXPECT_NEAR(r.x, 1.0 - 3.3 + 10.0, 1e-12);
    EXPECT_NEAR(v.x, 0.0, 1e-15);
    Vec3 r2{1.0, 2.0, -0.05};
    Vec3 v2{0.0, 0.0, -0.01};
    wrapIntoBox(box, r2, v2);
    EXPECT_NEAR(r2.z, 5.95, 1e-12);
    EXPECT_NEAR(r2.x, 4.3, 1e-12);
    EXPECT_NEAR(v2.x, 0.06, 1e-15);
}

TEST(LeesEdwards, OffsetAdvancesAndWraps)
{
    LeesEdwardsBox box = shearedBox();
    box.advance(100.0); // 3.3 + 0.06*100 = 9.3
    EXPECT_NEAR(box.offset, 9.3, 1e-12);
    box.advance(20.0); // 10.5: continuous until the next rebuild wraps it
    EXPECT_NEAR(box.offset, 10.5, 1e-12);
    box.wrapOffset();
    EXPECT_NEAR(box.offset, 0.5, 1e-12);
}

TEST(LeesEdwards, ImageTableReproducesMinimumImage)
{
    LeesEdwardsBox box = shearedBox();
    const ImageTable t = imageTable(box);
    const Vec3 ri{2.0, 7.9, 5.8}, rj{8.8, 0.2, 0.3};
    int iz;
    const Vec3 r = separation(box, ri, rj, iz);
    // By hand: j's upper image at x = 8.8 + 3.3 - 10 = 2.1, y = 8.2, z = 6.3.
    const Vec3 s = t.shift[imageCode(-1, 1, 1)];
    EXPECT_NEAR(ri.x - rj.x - s.x, r.x, 1e-12);
    EXPECT_NEAR(ri.y - rj.y - s.y, r.y, 1e-12);
    EXPECT_NEAR(ri.z - rj.z - s.z, r.z, 1e-12);
    EXPECT_NEAR(r.x, -0.1, 1e-12);
    EXPECT_NEAR(r.y, -0.3, 1e-12);
    EXPECT_DOUBLE_EQ(t.velocityShift[imageCode(-1, 1, 1)], 0.06);
}
