// Axis titles of swept fields (field_label.hpp): a velocity named by the fluid that carries it,
// a top-level field in words with its unit, an unknown field as its path.
#include "sph/caselib/field_label.hpp"

#include <gtest/gtest.h>

#include "sph/caselib/case_file.hpp"

namespace sph::caselib {
namespace {

TEST(FieldLabel, NamesWhatTheSweepVaries) {
  const auto c = load_case_file(std::string(SPH_CASES_DIR) + "/duct_periodic_2d.yaml");
  EXPECT_EQ(field_label(c, "fluid_blocks[0].velocity.x"), "water velocity (m/s)");
  EXPECT_EQ(field_label(c, "fluid_blocks[1].velocity.x"), "oil velocity (m/s)");
  EXPECT_EQ(field_label(c, "fluid_blocks[1].velocity.y"), "oil velocity y (m/s)");
  EXPECT_EQ(field_label(c, "fluid_blocks[9].velocity.x"), "block 9 velocity (m/s)");
  EXPECT_EQ(field_label(c, "particle_spacing"), "particle spacing (m)");
  EXPECT_EQ(field_label(c, "inclination_deg"), "inclination (°)");
  EXPECT_EQ(field_label(c, "time.end_time"), "time.end_time (s)");
  EXPECT_EQ(field_label(c, "smoothing.coef_h"), "smoothing.coef_h");
  const auto inlet = load_case_file(std::string(SPH_CASES_DIR) + "/duct_inlet_2d.yaml");
  EXPECT_EQ(field_label(inlet, "open_boundaries.inlet[0].velocity"), "water inlet velocity (m/s)");
  EXPECT_EQ(field_label(inlet, "open_boundaries.inlet[1].velocity"), "oil inlet velocity (m/s)");
}

}  // namespace
}  // namespace sph::caselib
