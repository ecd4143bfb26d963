// Positions keep their accuracy far from the origin. A strip of fluid (dp = 5e-4 m, the finest
// duct resolution of docs/ducts.md) translates at 1 m/s through its periodic boundary for a whole
// period (0.05 m), at a uniform density 1% above ρ0, so the pressure forces are large and must
// cancel. Round-off alone leaves some velocity noise; the test holds that the strip at x = 3 m
// (the far end of a 3 m duct) and at x = 1000 m shows no more of it than the strip at the origin.
// With float absolute coordinates the separations at 3 m would carry errors of 2.4e-7 m (5e-4 dp),
// and at 1000 m of 6e-5 m (0.12 dp). Cell-relative offsets (cell_list.hpp) make the separations
// independent of where the pair is. Measured: 3.6e-6, 3.6e-6 and 4.5e-6 m/s.
#include <gtest/gtest.h>

#include "../common/test_scenes.hpp"

TEST(Precision, TranslationFarFromOriginIsAsAccurateAsAtOrigin) {
  const sph::test::SolverFactory cpu = [](const auto& c, const auto& p, const auto& s) {
    return sph::make_cpu_solver(c, p, s);
  };
  const auto at0 = sph::test::translate_strip(cpu, 0.0, 0.05, 0.05);
  const auto at3 = sph::test::translate_strip(cpu, 3.0, 0.05, 0.05);
  const auto at1000 = sph::test::translate_strip(cpu, 1000.0, 0.05, 0.05);
  EXPECT_LT(at0.velocity, 5e-5);
  EXPECT_LT(at3.velocity, 2 * at0.velocity);
  EXPECT_LT(at1000.velocity, 2 * at0.velocity);
  EXPECT_LT(at3.drift, 2 * at0.drift + 1e-9);
  EXPECT_LT(at1000.drift, 2 * at0.drift + 1e-9);
}
