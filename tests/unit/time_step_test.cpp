// The Δt rule (physics/time_step.hpp), which the CPU's guard and the CUDA backend's one-thread
// kernel both run: each limit governs where it should, with the value docs/physics.md gives it.
#include <gtest/gtest.h>

#include <cmath>

#include "sph/engine/guard.hpp"
#include "sph/physics/time_step.hpp"

namespace {

// h = 0.01 m, c0 = 20 m/s, CFL 0.2, no laminar viscosity, no surface tension, floor 1e-7 s.
sph::DtRule plain_rule() { return {0.01, 20.0, 0.2, 0.0, 0.0, 0.0, 1e-7}; }
constexpr double kNoCap = 1e9;

}  // namespace

TEST(DtRule, AcousticLimitWithoutForces) {
  const auto d = plain_rule().decide(0.0, 0.0, kNoCap);
  EXPECT_EQ(d.limit, sph::DtLimit::kAcoustic);
  EXPECT_DOUBLE_EQ(d.dt, 0.2 * 0.01 / 20.0);
  EXPECT_FALSE(d.below_floor);
  // The viscous term adds to the sound speed: h / (c0 + max |h v·r / (r² + η²)|).
  EXPECT_DOUBLE_EQ(plain_rule().decide(0.0, 5.0, kNoCap).dt, 0.2 * 0.01 / 25.0);
}

TEST(DtRule, ForceLimitWhenAccelerationIsLarge) {
  const double f = 1e6;  // m/s²: sqrt(h/f) = 1e-4 s, under h/c0 = 5e-4 s
  const auto d = plain_rule().decide(f * f, 0.0, kNoCap);
  EXPECT_EQ(d.limit, sph::DtLimit::kForce);
  EXPECT_NEAR(d.dt, 0.2 * std::sqrt(0.01 / f), 1e-15);
}

TEST(DtRule, ViscousAndCapillaryLimitsTakeOverWhenSmaller) {
  sph::DtRule r = plain_rule();
  r.nu_max = 1.0;  // 0.125 h² / ν = 1.25e-5 s, under 1e-4 s
  auto d = r.decide(0.0, 0.0, kNoCap);
  EXPECT_EQ(d.limit, sph::DtLimit::kViscous);
  EXPECT_DOUBLE_EQ(d.dt, 0.125 * 0.01 * 0.01 / 1.0);
  r.dt_capillary = 1e-6;
  d = r.decide(0.0, 0.0, kNoCap);
  EXPECT_EQ(d.limit, sph::DtLimit::kCapillary);
  EXPECT_DOUBLE_EQ(d.dt, 1e-6);
}

TEST(DtRule, FixedStepIgnoresTheLimits) {
  sph::DtRule r = plain_rule();
  r.dt_fixed = 3e-5;
  const auto d = r.decide(1e12, 1e3, kNoCap);
  EXPECT_EQ(d.limit, sph::DtLimit::kFixed);
  EXPECT_DOUBLE_EQ(d.dt, 3e-5);
}

TEST(DtRule, OutputTimeShortensTheStep) {
  const auto d = plain_rule().decide(0.0, 0.0, 2e-5);
  EXPECT_EQ(d.limit, sph::DtLimit::kOutputTime);
  EXPECT_DOUBLE_EQ(d.dt, 2e-5);
  EXPECT_FALSE(d.below_floor);
}

TEST(DtRule, UnderTheFloorTheStepIsRefused) {
  const double f = 1e12;  // 0.2 sqrt(h/f) = 2e-8 s, under the floor of 1e-7 s
  const auto d = plain_rule().decide(f * f, 0.0, 1e-9);
  EXPECT_TRUE(d.below_floor);
  EXPECT_EQ(d.limit, sph::DtLimit::kForce);  // the limit that fell, not the output cap
  const sph::StepResult r = sph::guard::step_result(plain_rule(), d);
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->limit, "dt_floor");
}
