// The bundled assets' meshes: closed, outward, the sizes asked for, and a mug that is a cup (its inside is empty).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "settle/asset_shapes.h"
#include "settle/error.h"
#include "test_support.h"

namespace settle {
namespace {

/// Signed volume by the divergence theorem: positive when the faces point outward.
double signedVolume(const Mesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]]));
  return v / 6.0;
}

/// Inside by the parity of crossings of a ray in a direction no face or edge of these shapes lines up with.
bool inside(const Mesh& m, const Vec3& p) {
  const Vec3 d = Vec3(0.123, 0.347, 0.929).normalized();
  int crossings = 0;
  for (const auto& t : m.triangles) {
    const Vec3 a = m.vertices[t[0]], e1 = m.vertices[t[1]] - a, e2 = m.vertices[t[2]] - a;
    const Vec3 h = d.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-15) continue;
    const Vec3 s = p - a;
    const double u = s.dot(h) / det;
    const Vec3 q = s.cross(e1);
    const double v = d.dot(q) / det;
    if (u < 0 || v < 0 || u + v > 1) continue;
    if (e2.dot(q) / det > 0) ++crossings;
  }
  return crossings % 2 == 1;
}

void expectClosedOutward(const Mesh& m) {
  EXPECT_TRUE(m.stats.watertight) << m.name;
  EXPECT_EQ(m.stats.open_edges, 0u) << m.name;
  EXPECT_EQ(m.stats.nonmanifold_edges, 0u) << m.name;
  EXPECT_EQ(m.stats.flipped_faces, 0u) << m.name << ": built with faces the wrong way";
  EXPECT_EQ(m.stats.degenerate_removed, 0u) << m.name;
  EXPECT_GT(signedVolume(m), 0) << m.name;
  EXPECT_LE(m.triangles.size(), 4000u) << m.name;
}

TEST(AssetShapes, MugIsAClosedCupWithAHandle) {
  const double r = 0.04, h = 0.1, w = 0.005;
  const Mesh mug = makeMug(r, h, w, true, 48);
  expectClosedOutward(mug);
  EXPECT_EQ(mug.stats.components, 2u);  // cup and handle
  test::expectNear(mug.bounds.min(), Vec3(-r, -r, 0), 1e-12);
  EXPECT_NEAR(mug.bounds.max().z(), h, 1e-12);
  EXPECT_NEAR(mug.bounds.max().y(), r, 1e-12);
  EXPECT_GT(mug.bounds.max().x(), r + 0.02);  // the handle sticks out on +x
  EXPECT_LT(mug.bounds.max().x(), r + 0.06);

  // a cup, not a solid cylinder: the inside is empty, the wall, the floor and the handle are solid
  EXPECT_FALSE(inside(mug, Vec3(0, 0, 0.5 * h)));
  EXPECT_FALSE(inside(mug, Vec3(0.5 * r, 0.3 * r, 0.9 * h)));
  EXPECT_TRUE(inside(mug, Vec3(0, 0, 0.5 * w)));
  EXPECT_TRUE(inside(mug, Vec3(0, -(r - 0.5 * w), 0.5 * h)));
  EXPECT_TRUE(inside(mug, Vec3(r + 0.3 * 0.3 * h + 0.3 * h, 0, 0.55 * h)));  // the outermost point of the handle's bend
  EXPECT_FALSE(inside(mug, Vec3(r + 0.3 * 0.3 * h, 0, 0.55 * h)));           // through the handle's eye
  EXPECT_FALSE(inside(mug, Vec3(0, 0, 1.01 * h)));

  // the cup's volume is its shell (a polygon of 48 sides), plus a little for the handle
  const double polygon = 0.5 * 48 * std::sin(2 * std::numbers::pi / 48);  // area of a unit-radius 48-gon
  const double shell = polygon * (r * r * h - (r - w) * (r - w) * (h - w));
  const double v = signedVolume(mug);
  EXPECT_GT(v, shell);
  EXPECT_LT(v, shell * 1.4);
}

TEST(AssetShapes, MugWithoutHandleIsOneShell) {
  const Mesh mug = makeMug(0.03, 0.08, 0.004, false, 32);
  expectClosedOutward(mug);
  EXPECT_EQ(mug.stats.components, 1u);
  const double polygon = 0.5 * 32 * std::sin(2 * std::numbers::pi / 32);
  EXPECT_NEAR(signedVolume(mug), polygon * (0.03 * 0.03 * 0.08 - 0.026 * 0.026 * 0.076), 1e-12);
  EXPECT_NEAR(mug.bounds.max().x(), 0.03, 1e-12);
}

TEST(AssetShapes, BinIsAnOpenBoxWithWalls) {
  const double wd = 0.4, dp = 0.3, h = 0.15, w = 0.01;
  const Mesh bin = makeBin(wd, dp, h, w);
  expectClosedOutward(bin);
  EXPECT_EQ(bin.stats.components, 1u);
  test::expectNear(bin.bounds.min(), Vec3(-0.2, -0.15, 0), 1e-12);
  test::expectNear(bin.bounds.max(), Vec3(0.2, 0.15, h), 1e-12);
  EXPECT_NEAR(signedVolume(bin), wd * dp * h - (wd - 2 * w) * (dp - 2 * w) * (h - w), 1e-12);
  EXPECT_FALSE(inside(bin, Vec3(0.01, 0.02, 0.5 * h)));
  EXPECT_TRUE(inside(bin, Vec3(0.01, 0.02, 0.5 * w)));
  EXPECT_TRUE(inside(bin, Vec3(0.2 - 0.5 * w, 0.02, 0.5 * h)));
}

TEST(AssetShapes, ShelfHasBoards) {
  const Mesh shelf = makeShelf(0.5, 0.3, 0.6, 0.015, 2);
  expectClosedOutward(shelf);
  EXPECT_EQ(shelf.stats.components, 7u);  // bottom, top, two sides, back, two boards
  test::expectNear(shelf.bounds.min(), Vec3(-0.25, -0.15, 0), 1e-12);
  test::expectNear(shelf.bounds.max(), Vec3(0.25, 0.15, 0.6), 1e-12);
  const double gap = (0.6 - 4 * 0.015) / 3;
  EXPECT_TRUE(inside(shelf, Vec3(0, 0, 0.015 + gap + 0.5 * 0.015)));  // the first board
  EXPECT_FALSE(inside(shelf, Vec3(0, 0, 0.015 + 0.5 * gap)));         // the space under it
}

TEST(AssetShapes, BadSizesThrow) {
  EXPECT_THROW(makeMug(0.04, 0.1, 0.05), Error);
  EXPECT_THROW(makeMug(-0.04, 0.1, 0.005), Error);
  EXPECT_THROW(makeMug(0.04, 0.1, 0.005, true, 3), Error);
  EXPECT_THROW(makeBin(0.1, 0.1, 0.1, 0.06), Error);
  EXPECT_THROW(makeBin(0.1, 0.0, 0.1, 0.01), Error);
  EXPECT_THROW(makeShelf(0.5, 0.3, 0.05, 0.015, 2), Error);
}

}  // namespace
}  // namespace settle
