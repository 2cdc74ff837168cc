#include "sdph_bubble.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

// A 2-D bed 0.57 m x 1.0 m on a fine grid: packed (alpha_g = 0.45) up to `bed_height`,
// freeboard (alpha_g = 1) above, with gas discs (alpha_g = 0.95) drawn in.
struct Bed {
  sdph::BubbleGrid grid;
  std::vector<double> alpha_g;
  Bed(int nx, int ny, double bed_height)
  {
    grid.dimension = 2;
    grid.n[0] = nx;
    grid.n[1] = ny;
    grid.spacing[0] = 0.57 / nx;
    grid.spacing[1] = 1.0 / ny;
    alpha_g.resize(static_cast<size_t>(nx) * ny);
    for (int j = 0; j < ny; j++)
      for (int i = 0; i < nx; i++)
        alpha_g[i + nx * j] = (j + 0.5) * grid.spacing[1] < bed_height ? 0.45 : 1.0;
  }
  void disc(double cx, double cy, double radius)
  {
    for (int j = 0; j < grid.n[1]; j++)
      for (int i = 0; i < grid.n[0]; i++) {
        const double x = (i + 0.5) * grid.spacing[0], y = (j + 0.5) * grid.spacing[1];
        if (std::hypot(x - cx, y - cy) < radius) alpha_g[i + grid.n[0] * j] = 0.95;
      }
  }
  sdph::BubbleSettings orifice() const
  {
    sdph::BubbleSettings settings;
    settings.orifice_lo[0] = 0.285 - 0.0075;
    settings.orifice_hi[0] = 0.285 + 0.0075;
    settings.min_size = 4 * grid.spacing[0] * grid.spacing[1];
    return settings;
  }
};

}    // namespace

TEST(Bubble, EquivalentDiameter)
{
  EXPECT_NEAR(sdph::bubble_equivalent_diameter(M_PI * 0.01, 2), 0.2, 1e-14);
  EXPECT_NEAR(sdph::bubble_equivalent_diameter(M_PI / 6 * 0.001, 3), 0.1, 1e-14);
}

TEST(Bubble, SurfaceIsTheTopOfTheBed)
{
  Bed bed(57, 200, 0.5);
  bed.disc(0.285, 0.2, 0.1);    // a bubble in the bed does not move the surface
  EXPECT_NEAR(sdph::bubble_surface_height(bed.grid, bed.alpha_g, 0.85), 0.5, 1e-12);
}

// A disc resting on the orifice: attached, area of the disc within the pixel error, the
// freeboard above the bed excluded.
TEST(Bubble, AttachedDiscAtTheOrifice)
{
  Bed bed(570, 1000, 0.5);
  const double radius = 0.08;
  bed.disc(0.285, radius * 0.9, radius);
  const auto report = sdph::find_bubble(bed.grid, bed.alpha_g, bed.orifice());
  ASSERT_TRUE(report.at_orifice.found);
  EXPECT_FALSE(report.detached);
  const double clipped_area = [&] {    // the disc below y = 0 is cut off by the distributor
    const double d = radius * 0.9, half_angle = std::acos(d / radius);
    return M_PI * radius * radius -
        (radius * radius * half_angle - d * std::sqrt(radius * radius - d * d));
  }();
  EXPECT_NEAR(report.bubble().size, clipped_area, 0.005 * clipped_area);
  EXPECT_NEAR(report.bubble().centroid[0], 0.285, 1e-3);
  EXPECT_NEAR(report.bubble().top, 1.9 * radius, 2e-3);
  EXPECT_NEAR(report.surface, 0.5, 1e-12);
  EXPECT_EQ(report.regions, 1);
}

// After pinch-off: a large bubble above a small jet at the orifice.
TEST(Bubble, DetachedBubbleAboveTheJet)
{
  Bed bed(570, 1000, 0.5);
  bed.disc(0.285, 0.25, 0.1);
  bed.disc(0.285, 0.0, 0.03);
  const auto report = sdph::find_bubble(bed.grid, bed.alpha_g, bed.orifice());
  ASSERT_TRUE(report.at_orifice.found);
  ASSERT_TRUE(report.largest_away.found);
  EXPECT_TRUE(report.detached);
  EXPECT_NEAR(report.bubble().equivalent_diameter, 0.2, 0.002);
  EXPECT_NEAR(report.bubble().centroid[1], 0.25, 1e-3);
  EXPECT_EQ(report.regions, 2);
}

// Gas away from the orifice but smaller than the region at it does not count as detached,
// and a bubble that reaches the freeboard is cut at the surface.
TEST(Bubble, SmallPocketIsNotADetachment)
{
  Bed bed(57, 100, 0.5);
  bed.disc(0.285, 0.05, 0.1);
  bed.disc(0.05, 0.3, 0.03);
  auto report = sdph::find_bubble(bed.grid, bed.alpha_g, bed.orifice());
  EXPECT_FALSE(report.detached);
  EXPECT_TRUE(report.largest_away.found);

  Bed erupting(57, 100, 0.5);
  erupting.disc(0.285, 0.45, 0.1);
  auto settings = erupting.orifice();
  settings.orifice_lo[0] = 0.0;
  settings.orifice_hi[0] = 0.57;
  report = sdph::find_bubble(erupting.grid, erupting.alpha_g, settings);
  ASSERT_TRUE(report.bubble().found);
  EXPECT_LE(report.bubble().top, 0.5 + 1e-12);
}

TEST(Bubble, SphereIn3D)
{
  sdph::BubbleGrid grid;
  grid.dimension = 3;
  grid.vertical = 2;
  const int n = 80;
  for (int d = 0; d < 3; d++) {
    grid.n[d] = n;
    grid.spacing[d] = 1.0 / n;
  }
  std::vector<double> alpha_g(static_cast<size_t>(n) * n * n, 0.45);
  const double radius = 0.2;
  for (int k = 0; k < n; k++)
    for (int j = 0; j < n; j++)
      for (int i = 0; i < n; i++) {
        const double x = (i + 0.5) / n - 0.5, y = (j + 0.5) / n - 0.5, z = (k + 0.5) / n - 0.4;
        if (x * x + y * y + z * z < radius * radius) alpha_g[i + n * (j + n * k)] = 0.9;
      }
  sdph::BubbleSettings settings;
  settings.surface_auto = false;
  settings.surface = 0.9;
  settings.orifice_lo[0] = settings.orifice_lo[1] = 0.45;
  settings.orifice_hi[0] = settings.orifice_hi[1] = 0.55;
  const auto report = sdph::find_bubble(grid, alpha_g, settings);
  EXPECT_TRUE(report.detached);
  EXPECT_FALSE(report.at_orifice.found);
  EXPECT_NEAR(report.bubble().equivalent_diameter, 2 * radius, 0.01 * 2 * radius);
  EXPECT_NEAR(report.bubble().centroid[2], 0.4, 1e-3);
}
