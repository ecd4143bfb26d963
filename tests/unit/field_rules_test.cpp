// The rules case.proto declares on its fields ((sph.v1.rule)): each number outside its declared
// range refused with the range's words, a field left out taking the declared default (a 0 that is
// written judged by the rule like any other value), and every
// number of the case carrying a declaration.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include <google/protobuf/descriptor.h>

#include "sph/model/case_defaults.hpp"
#include "sph/caselib/case_file.hpp"
#include "good_case.hpp"
#include "sph/v1/field_rule.pb.h"

namespace {

const char* const kGood = sph::test::kGoodCase;

std::vector<std::string> errors_with(const std::string& path, const std::string& value) {
  auto c = sph::caselib::parse_case(kGood);
  sph::caselib::set_field(c, path, value);
  std::vector<std::string> out;
  for (const auto& e : sph::caselib::validate(c)) out.push_back(e.to_string());
  return out;
}

TEST(FieldRules, ANumberOutsideItsDeclaredRangeIsRefusedInTheRangesWords) {
  EXPECT_EQ(errors_with("time.cfl", "1.5"),
            std::vector<std::string>{"time.cfl = 1.5: must be in (0, 1] (leave it out for the default, 0.2)"});
  EXPECT_EQ(errors_with("smoothing.coef_h", "0.2"),
            std::vector<std::string>{"smoothing.coef_h = 0.2: must be in [0.5, 3] (leave it out for the default, 1.0)"});
  EXPECT_EQ(errors_with("dimensions", "4").front(), "dimensions = 4: must be 2 or 3");  // then the boxes, read as 3D
  EXPECT_EQ(errors_with("fluid.gamma", "1"),
            std::vector<std::string>{"fluid.gamma = 1: must be in (1, 20] (leave it out for the default, 7)"});
  EXPECT_EQ(errors_with("time.verlet_corrector_steps", "-3"),
            std::vector<std::string>{"time.verlet_corrector_steps = -3: must be ≥ 1 (leave it out for the default, 40)"});
  EXPECT_EQ(errors_with("fluid_blocks[0].phase", "2"), std::vector<std::string>{"fluid_blocks[0].phase = 2: must be 0 or 1"});
  EXPECT_EQ(errors_with("inclination_deg", "91"), std::vector<std::string>{"inclination_deg = 91: must be in [-90, 90]"});
}

TEST(FieldRules, ARequiredNumberLeftOutIsRefusedByItsRange) {
  EXPECT_EQ(errors_with("particle_spacing", "0"), std::vector<std::string>{"particle_spacing = 0: must be > 0"});
  EXPECT_EQ(errors_with("fluid.density", "0"), std::vector<std::string>{"fluid.density = 0: must be > 0"});
}

// A field with a default takes it only when left out: a 0 that is written is the user's value,
// refused by the field's rule where 0 is outside it (it used to be taken for "left out" and
// replaced by the default without a word). Every optional number of the case whose range
// excludes 0 is tried, found by walking case.proto's declarations.
TEST(FieldRules, AZeroThatIsWrittenIsJudgedNotReplacedByTheDefault) {
  const char* const with_every_part = R"(
name: t
dimensions: 2
particle_spacing: 0.02
fluid: { density: 1000, viscosity: { laminar_sps: { kinematic_viscosity: 1e-6 } } }
gravity: { y: -9.81 }
fluid_blocks: [ { box: { min: { x: 0, y: 0 }, max: { x: 1, y: 0.5 } } } ]
containers: [ { inner: { min: { x: 0, y: 0 }, max: { x: 1, y: 1 } }, walls: [SIDE_X_MIN, SIDE_X_MAX, SIDE_Y_MIN] } ]
walls: [ { box: { min: { x: 0.2, y: 0.6 }, max: { x: 0.3, y: 0.7 } }, motion: { velocity: { x: 0.1 } } } ]
time: { end_time: 0.1, output_interval: 0.05 }
)";
  const std::vector<std::string> paths = {
      "smoothing.coef_h", "fluid.viscosity.laminar_sps.smagorinsky", "fluid.sound_speed", "fluid.sound_speed_factor",
      "fluid.gamma", "shifting.coefficient", "shifting.free_surface_threshold", "density_diffusion.delta",
      "walls[0].motion.stop_time", "containers[0].layers", "time.verlet_corrector_steps", "time.cfl", "time.min_dt",
      "stability.max_density_error"};
  int refused = 0;
  for (const auto& path : paths) {
    auto c = sph::caselib::parse_case(with_every_part);
    sph::caselib::set_field(c, path, "0");
    const auto errors = sph::caselib::validate(c);
    const bool named = std::any_of(errors.begin(), errors.end(), [&](const auto& e) { return e.path == path; });
    EXPECT_TRUE(named) << path << " = 0 was accepted";
    refused += named;
  }
  EXPECT_EQ(refused, int(paths.size()));
  // Where 0 is inside the range it is used: blin = 0 turns the SPS model's isotropic part off.
  auto c = sph::caselib::parse_case(with_every_part);
  sph::caselib::set_field(c, "fluid.viscosity.laminar_sps.blin", "0");
  EXPECT_EQ(sph::caselib::to_config(c).sps_blin, 0.0);
  // The name likewise: written empty, it is refused.
  std::string unnamed = kGood;
  unnamed.replace(unnamed.find("name: t"), 7, "name: ''");
  const auto errors = sph::caselib::validate(sph::caselib::parse_case(unnamed));
  EXPECT_TRUE(std::any_of(errors.begin(), errors.end(), [](const auto& e) { return e.path == "name"; }));
}

TEST(FieldRules, AFieldLeftOutTakesItsDeclaredDefault) {
  auto c = sph::caselib::parse_case(kGood);
  const auto cfg = sph::caselib::to_config(c);
  EXPECT_EQ(cfg.coefh, sph::case_defaults::smoothing_coef_h);
  EXPECT_EQ(cfg.cfl, sph::case_defaults::time_cfl);
  EXPECT_EQ(cfg.gamma, sph::case_defaults::fluid_gamma);
  EXPECT_EQ(cfg.c0_factor, sph::case_defaults::fluid_sound_speed_factor);
  EXPECT_EQ(cfg.verlet_corrector_steps, sph::case_defaults::time_verlet_corrector_steps);
  EXPECT_EQ(cfg.max_density_error, sph::case_defaults::stability_max_density_error);
}

// The declared default is what the engine gets, whatever the number: the constant the generator
// wrote for a field is the rule's default_value read back from the proto at run time.
TEST(FieldRules, TheEnginesDefaultsAreTheDeclaredOnes) {
  const auto rule_default = [](const google::protobuf::Descriptor* d, const char* field) {
    return std::stod(d->FindFieldByName(field)->options().GetExtension(sph::v1::rule).default_value());
  };
  EXPECT_EQ(rule_default(sph::v1::Smoothing::descriptor(), "coef_h"), sph::case_defaults::smoothing_coef_h);
  EXPECT_EQ(rule_default(sph::v1::Time::descriptor(), "cfl"), sph::case_defaults::time_cfl);
  EXPECT_EQ(rule_default(sph::v1::Fluid::descriptor(), "gamma"), sph::case_defaults::fluid_gamma);
  EXPECT_EQ(rule_default(sph::v1::OpenBoundaries::descriptor(), "spares"), sph::case_defaults::open_boundaries_spares);
}

// A number added to the case without a declaration would have no unit, default or range in the
// docs, the schema or the checks. Vec3's components take their unit from the field holding them.
TEST(FieldRules, EveryNumberOfACaseIsDeclared) {
  using google::protobuf::FieldDescriptor;
  std::vector<const google::protobuf::Descriptor*> todo{sph::v1::CaseSpec::descriptor()}, seen;
  std::vector<std::string> undeclared;
  while (!todo.empty()) {
    const auto* d = todo.back();
    todo.pop_back();
    if (std::find(seen.begin(), seen.end(), d) != seen.end()) continue;
    seen.push_back(d);
    for (int k = 0; k < d->field_count(); ++k) {
      const FieldDescriptor* f = d->field(k);
      if (f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
        todo.push_back(f->message_type());
      } else if (f->cpp_type() != FieldDescriptor::CPPTYPE_BOOL && f->cpp_type() != FieldDescriptor::CPPTYPE_ENUM &&
                 f->cpp_type() != FieldDescriptor::CPPTYPE_STRING && d != sph::v1::Vec3::descriptor() &&
                 !f->options().HasExtension(sph::v1::rule)) {
        undeclared.push_back(f->full_name());
      }
    }
  }
  EXPECT_TRUE(undeclared.empty()) << "numbers with no (sph.v1.rule): " << ::testing::PrintToString(undeclared);
  EXPECT_GT(seen.size(), 30u);  // the walk reached the case's messages
}

}  // namespace
