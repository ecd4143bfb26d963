#include <gtest/gtest.h>

#include "sph/physics/eos.hpp"

TEST(TaitEos, RoundTripAndReference) {
  for (float gamma : {7.f, 1.4f, 3.f}) {
    const sph::TaitEos eos(998.f, 30.f, gamma);
    EXPECT_FLOAT_EQ(eos.pressure(998.f), 0.f);
    EXPECT_NEAR(eos.b, 30.0 * 30.0 * 998.0 / gamma, 1e-2);
    for (float p : {-1000.f, 0.f, 100.f, 1e4f, 5e4f}) {
      const float rho = eos.density(p);
      EXPECT_NEAR(eos.pressure(rho), p, 1e-3 * eos.b) << "gamma " << gamma << " p " << p;
    }
  }
}

TEST(TaitEos, SoundSpeedIsDerivative) {
  const sph::TaitEos eos(1000.f, 20.f, 7.f);
  const float rho = 1010.f, e = 0.5f;
  const double dpdrho = (double(eos.pressure(rho + e)) - eos.pressure(rho - e)) / (2 * e);
  EXPECT_NEAR(eos.sound_speed(rho), std::sqrt(dpdrho), 1e-2);
}
