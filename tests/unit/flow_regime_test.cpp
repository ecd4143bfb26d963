// The regime measures and labels on frames built with a known answer: each regime drawn on the
// particle lattice, the measures checked against the drawing (interface height, wavelength,
// drop count and sizes, holdup) and the label against the regime drawn.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "sph/analysis/flow_regime.hpp"

namespace sph {
namespace {

constexpr double kL = 0.1, kD = 0.01, kDp = 2.5e-4, kPi = 3.14159265358979323846;

DuctGeometry duct() {
  DuctGeometry g;
  g.x_min = 0;
  g.x_max = kL;
  g.bottom = 0;
  g.top = kD;
  g.periodic_x = true;
  g.dp = kDp;
  g.dims = 2;
  g.heavy_phase = 0;
  return g;
}

// Fluid on the lattice over the duct; `phase(x, y)` draws the regime. Walls (boundary
// particles) above and below, and some fluid outside the duct, which the analysis must ignore.
Frame draw(const std::function<int(double, double)>& phase) {
  Frame f;
  auto add = [&](double x, double y, int kind, int ph) {
    f.pos.insert(f.pos.end(), {x, y, 0});
    f.vel.insert(f.vel.end(), {0.f, 0.f, 0.f});
    f.rho.push_back(1000.f);
    f.pressure.push_back(0.f);
    f.kind.push_back(kind);
    f.phase.push_back(ph);
    ++f.n;
  };
  for (double x = kDp / 2; x < kL; x += kDp) {
    for (double y = kDp / 2; y < kD; y += kDp) add(x, y, 1, phase(x, y));
    add(x, -kDp / 2, 0, 0);
    add(x, kD + kDp / 2, 0, 0);
  }
  add(5 * kL, kD / 2, 1, 1);  // a stray particle far away
  return f;
}

TEST(FlowRegime, StratifiedSmooth) {
  const Frame f = draw([](double, double y) { return y < 0.4 * kD ? 0 : 1; });
  const auto m = measure_regime(f, duct());
  EXPECT_NEAR(m.holdup_heavy, 0.4, 1e-9);
  EXPECT_NEAR(m.interface_mean, 0.4 * kD, 1e-9);
  EXPECT_LT(m.interface_std, 1e-12);
  EXPECT_EQ(m.interface_wavelength, 0);
  EXPECT_EQ(m.regions[0], 1);
  EXPECT_EQ(m.regions[1], 1) << "periodic: the layer wraps around";
  EXPECT_EQ(m.bridged_share, 0);
  EXPECT_EQ(classify_regime(m, duct()).regime, FlowRegime::kStratifiedSmooth);
}

TEST(FlowRegime, StratifiedWavyWithItsWavelength) {
  const double A = 0.15 * kD, lambda = kL / 4;
  const Frame f = draw([&](double x, double y) { return y < 0.5 * kD + A * std::sin(2 * kPi * x / lambda) ? 0 : 1; });
  const auto m = measure_regime(f, duct());
  EXPECT_NEAR(m.interface_wavelength, lambda, 1e-12);
  EXPECT_NEAR(m.interface_std, A / std::sqrt(2.0), 0.5 * kDp);
  EXPECT_NEAR(m.interface_mean, 0.5 * kD, 0.5 * kDp);
  EXPECT_EQ(m.regions[0], 1);
  EXPECT_EQ(m.regions[1], 1);
  const auto v = classify_regime(m, duct());
  EXPECT_EQ(v.regime, FlowRegime::kStratifiedWavy) << v.reason;
}

// Round drops of radius R (light phase) in the heavy layer, centred on a grid.
int in_drop(double x, double y, double R, int n_x, double y_c) {
  for (int k = 0; k < n_x; ++k) {
    const double xc = (k + 0.5) * kL / n_x;
    if ((x - xc) * (x - xc) + (y - y_c) * (y - y_c) < R * R) return 1;
  }
  return 0;
}

TEST(FlowRegime, DispersedDropsCountedAndSized) {
  const double R = 4 * kDp;
  // A thin light layer on top; 20 drops in the heavy phase hold most of the light phase.
  const Frame f = draw([&](double x, double y) { return y > 0.9 * kD || in_drop(x, y, R, 20, 0.4 * kD) ? 1 : 0; });
  const auto m = measure_regime(f, duct());
  EXPECT_EQ(m.regions[1], 21);
  ASSERT_EQ(m.drop_diameters[1].size(), 20u);
  for (double d : m.drop_diameters[1]) EXPECT_NEAR(d, 2 * R, kDp) << "equivalent diameter of a lattice disc";
  EXPECT_GT(1 - m.largest_share[1], 0.2);
  const auto v = classify_regime(m, duct());
  EXPECT_EQ(v.regime, FlowRegime::kDispersed) << v.reason;
}

TEST(FlowRegime, DualContinuousWhenBothLayersHoldSomeDrops) {
  const double R = 4 * kDp;
  // Two continuous layers; 8 drops of light in the heavy layer (about 5 % of the light phase).
  const Frame f = draw([&](double x, double y) { return y > 0.5 * kD || in_drop(x, y, R, 8, 0.25 * kD) ? 1 : 0; });
  const auto m = measure_regime(f, duct());
  EXPECT_EQ(m.regions[1], 9);
  const double dropped = 1 - m.largest_share[1];
  EXPECT_GT(dropped, 0.02);
  EXPECT_LT(dropped, 0.2);
  const auto v = classify_regime(m, duct());
  EXPECT_EQ(v.regime, FlowRegime::kDualContinuous) << v.reason;
}

TEST(FlowRegime, SlugWhereTheHeavyPhaseFillsTheDiameter) {
  // Heavy liquid below; every 2.5 cm a 5 mm slug fills the duct, cutting the light layer.
  const Frame f = draw([](double x, double y) { return y < 0.5 * kD || std::fmod(x, 0.025) < 0.005 ? 0 : 1; });
  const auto m = measure_regime(f, duct());
  EXPECT_NEAR(m.bridged_share, 0.2, 0.03);
  EXPECT_EQ(m.regions[1], 4) << "the light phase cut into 4 bubbles";
  const auto v = classify_regime(m, duct());
  EXPECT_EQ(v.regime, FlowRegime::kSlug) << v.reason;
}

// Bubbly flow (the seed's case 3 fed through inlets): the heavy phase fills the duct and carries
// the light phase as 20 small bubbles, so it also fills the diameter in most slices. Dispersed,
// not slug: the light pockets between slugs are longer than D, bubbles are under D/2.
TEST(FlowRegime, BubblesInAFullDuctAreDispersedNotSlugs) {
  const double R = 4 * kDp;  // 2 mm bubbles in a 10 mm duct
  const Frame f = draw([&](double x, double y) { return in_drop(x, y, R, 20, 0.5 * kD) ? 1 : 0; });
  const auto m = measure_regime(f, duct());
  EXPECT_GT(m.bridged_share, 0.5) << "the heavy phase fills the diameter between the bubbles";
  EXPECT_EQ(m.regions[1], 20);
  const auto v = classify_regime(m, duct());
  EXPECT_EQ(v.regime, FlowRegime::kDispersed) << v.reason;
}

TEST(FlowRegime, AnnularCoreWrappedByTheHeavyPhase) {
  const Frame f = draw([](double, double y) { return y < 0.2 * kD || y > 0.8 * kD ? 0 : 1; });
  const auto m = measure_regime(f, duct());
  EXPECT_NEAR(m.annular_share, 1, 1e-12);
  EXPECT_EQ(classify_regime(m, duct()).regime, FlowRegime::kAnnular);
}

TEST(FlowRegime, AnEmptyDuctSaysSo) {
  auto g = duct();
  g.x_min = 2 * kL, g.x_max = 3 * kL;  // beyond the drawn fluid
  const auto m = measure_regime(draw([](double, double) { return 0; }), g);
  EXPECT_EQ(m.fluid_particles, 0u);
  EXPECT_EQ(classify_regime(m, g).regime, FlowRegime::kNoFluid);
}

TEST(FlowRegime, ADuctThatIsNotPeriodicKeepsItsEndsApart) {
  // Half the duct analysed, its ends not joined: only the particles inside count.
  auto g = duct();
  g.periodic_x = false;
  g.x_max = kL / 2;
  const Frame f = draw([](double, double y) { return y < 0.5 * kD ? 0 : 1; });
  const auto m = measure_regime(f, g);
  EXPECT_NEAR(m.holdup_heavy, 0.5, 1e-9);
  EXPECT_EQ(m.regions[0], 1);
  EXPECT_EQ(m.regions[1], 1);
  EXPECT_NEAR(m.slice_length * double(m.interface_height.size()), kL / 2, 1e-12);
}

// An open duct whose layer thickens downstream (the holdup still developing from the inlet): the
// tilt is reported as the slope and taken off before the std, so a smooth layer stays smooth;
// waves on the tilted layer still count. A periodic duct has no trend to remove.
TEST(FlowRegime, AnOpenDuctsTiltIsASlopeNotAWave) {
  DuctGeometry open = duct();
  open.periodic_x = false;
  const double slope = 0.02;  // 2 mm over the 0.1 m duct: 8 dp
  const Frame tilted = draw([&](double x, double y) { return y < 0.4 * kD + slope * x ? 0 : 1; });
  const auto m = measure_regime(tilted, open);
  EXPECT_NEAR(m.interface_slope, slope, 0.05 * slope);
  EXPECT_LT(m.interface_std, 0.5 * kDp);
  EXPECT_EQ(classify_regime(m, open).regime, FlowRegime::kStratifiedSmooth) << classify_regime(m, open).reason;
  const auto p = measure_regime(tilted, duct());
  EXPECT_EQ(p.interface_slope, 0);
  EXPECT_GT(p.interface_std, 2 * kDp) << "periodic: the tilt is a wave of the period's length";
  const double A = 0.15 * kD, lambda = kL / 4;
  const Frame wavy = draw([&](double x, double y) {
    return y < 0.4 * kD + slope * x + A * std::sin(2 * kPi * x / lambda) ? 0 : 1;
  });
  const auto w = measure_regime(wavy, open);
  EXPECT_NEAR(w.interface_wavelength, lambda, 1e-12);
  EXPECT_NEAR(w.interface_std, A / std::sqrt(2.0), 0.5 * kDp);
  EXPECT_EQ(classify_regime(w, open).regime, FlowRegime::kStratifiedWavy);
}

}  // namespace
}  // namespace sph
