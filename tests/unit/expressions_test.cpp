// Parameters, expressions and named parts of a case (caselib/src/expressions.cpp, case_file.cpp):
// each number written as an expression takes its value at reading and again after an override;
// every failure is reported at once with the field, the expression, its line and column; parts
// are addressed by name; and the seed's Y-junction, now written with parameters, gives each
// sweep point exactly the case its old index-addressed sweep gave.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <google/protobuf/util/message_differencer.h>

#include <filesystem>

#include "sph/driver/run.hpp"
#include "sph/model/particles.hpp"
#include "sph/scene/scene_builder.hpp"
#include "sph/caselib/case_file.hpp"

namespace {

const char* const kParameterized = R"yaml(
name: t
dimensions: 2
particle_spacing: 0.02
parameters:
  H: { value: 0.5, unit: m, description: the water's depth }
  W: 1
  g: 9.81
  c0: { value: "10 * sqrt(g * H)", unit: m/s }
fluid: { density: 1000, sound_speed: c0, viscosity: { artificial: { alpha: 0.05 } } }
gravity: { y: -g }
fluid_blocks: [ { name: water, box: { min: { x: 0, y: 0 }, max: { x: W, y: H } } } ]
containers:
  - name: tank
    inner: { min: { x: 0, y: 0 }, max: { x: "2 * W", y: "max(1, 2 * H)" } }
    walls: [SIDE_X_MIN, SIDE_X_MAX, SIDE_Y_MIN]
time: { end_time: 0.1, output_interval: 0.05 }
)yaml";

bool has_error(const sph::caselib::CaseError& e, const std::string& path, const std::string& words) {
  return std::any_of(e.errors().begin(), e.errors().end(), [&](const sph::caselib::FieldError& f) {
    return f.path == path && f.reason.find(words) != std::string::npos;
  });
}

TEST(Expressions, AreWorkedOutWhenTheCaseIsRead) {
  const auto c = sph::caselib::parse_case(kParameterized);
  EXPECT_DOUBLE_EQ(c.fluid().sound_speed(), 10 * std::sqrt(9.81 * 0.5));
  EXPECT_DOUBLE_EQ(c.gravity().y(), -9.81);
  EXPECT_DOUBLE_EQ(c.fluid_blocks(0).box().max().y(), 0.5);
  EXPECT_DOUBLE_EQ(c.containers(0).inner().max().x(), 2.0);
  EXPECT_DOUBLE_EQ(c.containers(0).inner().max().y(), 1.0);
  EXPECT_DOUBLE_EQ(c.parameters().at("c0").value(), 10 * std::sqrt(9.81 * 0.5));
  EXPECT_EQ(c.parameters().at("H").unit(), "m");
  EXPECT_EQ(c.expressions().at("fluid.sound_speed"), "c0");
  EXPECT_EQ(c.expressions().at("containers[0].inner.max.y"), "max(1, 2 * H)");
  EXPECT_TRUE(sph::caselib::validate(c).empty());
}

TEST(Expressions, AnOverrideOfAParameterMovesEveryNumberWrittenWithIt) {
  auto c = sph::caselib::parse_case(kParameterized);
  sph::caselib::set_field(c, "H", "0.8");  // by its bare name, as a sweep point writes it
  EXPECT_DOUBLE_EQ(c.fluid_blocks(0).box().max().y(), 0.8);
  EXPECT_DOUBLE_EQ(c.containers(0).inner().max().y(), 1.6);
  EXPECT_DOUBLE_EQ(c.fluid().sound_speed(), 10 * std::sqrt(9.81 * 0.8));  // through c0
  sph::caselib::set_field(c, "parameters.W", "1.5");
  EXPECT_DOUBLE_EQ(c.containers(0).inner().max().x(), 3.0);
  // An override of a field written as an expression replaces it; one written as text is one.
  sph::caselib::set_field(c, "containers[0].inner.max.x", "4");
  sph::caselib::set_field(c, "W", "1");
  EXPECT_DOUBLE_EQ(c.containers(0).inner().max().x(), 4.0);
  EXPECT_EQ(c.expressions().count("containers[0].inner.max.x"), 0u);
  sph::caselib::set_field(c, "fluid_blocks[0].box.max.x", "W / 2");
  EXPECT_DOUBLE_EQ(c.fluid_blocks(0).box().max().x(), 0.5);
  sph::caselib::set_field(c, "W", "1.6");
  EXPECT_DOUBLE_EQ(c.fluid_blocks(0).box().max().x(), 0.8);
}

TEST(Expressions, EveryFailureAtOnceWithTheFieldTheExpressionAndItsPlace) {
  std::string text = kParameterized;
  text.replace(text.find("max: { x: W, y: H }"), 19, "max: { x: Wd, y: H }");
  text.replace(text.find("\"2 * W\""), 7, "\"2 * W +\"");
  try {
    (void)sph::caselib::parse_case(text);
    FAIL() << "accepted";
  } catch (const sph::caselib::CaseError& e) {
    ASSERT_EQ(e.errors().size(), 2u) << e.what();
    EXPECT_TRUE(has_error(e, "fluid_blocks[0].box.max.x", "unknown name 'Wd' (the parameters are H, W, c0, g)")) << e.what();
    EXPECT_TRUE(has_error(e, "containers[0].inner.max.x", "not an expression muparser reads")) << e.what();
    for (const auto& f : e.errors()) EXPECT_GT(f.line, 0) << f.to_string();
    for (const auto& f : e.errors())
      if (f.path == "fluid_blocks[0].box.max.x") EXPECT_EQ(f.value, "Wd");
  }
  // A parameter that depends on itself, through another, is named with the cycle.
  try {
    (void)sph::caselib::parse_case(std::string(kParameterized).replace(std::string(kParameterized).find("W: 1"), 4,
                                                                     "W: \"2 * V\"\n  V: W"));
    FAIL() << "accepted";
  } catch (const sph::caselib::CaseError& e) {
    EXPECT_TRUE(has_error(e, "parameters.V.value", "depends on itself")) << e.what();
  }
  // A whole-number field must come out whole; a result must be finite.
  std::string layers = kParameterized;
  layers.replace(layers.find("walls: [SIDE_X_MIN"), 0, "layers: \"H * 5\"\n    ");
  try {
    (void)sph::caselib::parse_case(layers);
    FAIL() << "accepted";
  } catch (const sph::caselib::CaseError& e) {
    EXPECT_TRUE(has_error(e, "containers[0].layers", "not a whole number")) << e.what();
  }
  EXPECT_THROW(sph::caselib::parse_case(std::string(kParameterized).replace(std::string(kParameterized).find("W: 1"), 4, "W: 1 / 0")),
               sph::caselib::CaseError);
  // Text where a number belongs without parameters: unknown name, at its line.
  auto c = sph::caselib::parse_case(kParameterized);
  try {
    sph::caselib::set_field(c, "fluid.density", "rho");
    FAIL() << "accepted";
  } catch (const sph::caselib::CaseError& e) {
    EXPECT_TRUE(has_error(e, "fluid.density", "unknown name 'rho'")) << e.what();
  }
  EXPECT_THROW(sph::caselib::set_field(c, "U_oli", "1"), sph::caselib::CaseError);  // neither a field nor a parameter
}

TEST(Expressions, APartIsAddressedByItsNameAndNamesAreUnique) {
  auto c = sph::caselib::parse_case(kParameterized);
  sph::caselib::set_field(c, "fluid_blocks[water].velocity.x", "0.5");
  EXPECT_DOUBLE_EQ(c.fluid_blocks(0).velocity().x(), 0.5);
  sph::caselib::set_field(c, "containers[tank].layers", "3");
  EXPECT_EQ(c.containers(0).layers(), 3);
  try {
    sph::caselib::set_field(c, "fluid_blocks[oil].velocity.x", "0.5");
    FAIL() << "accepted";
  } catch (const sph::caselib::CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("no item of that name (its names: water)"), std::string::npos) << e.what();
  }
  sph::caselib::set_field(c, "fluid_blocks[1].box.min.x", "1.2");
  sph::caselib::set_field(c, "fluid_blocks[1].box.max.x", "1.4");
  sph::caselib::set_field(c, "fluid_blocks[1].box.max.y", "0.2");
  sph::caselib::set_field(c, "fluid_blocks[1].name", "water");
  const auto errors = sph::caselib::validate(c);
  EXPECT_TRUE(std::any_of(errors.begin(), errors.end(), [](const auto& e) {
    return e.path == "fluid_blocks[1].name" && e.reason.find("also the name of fluid_blocks[0]") != std::string::npos;
  })) << (errors.empty() ? "no error" : errors[0].to_string());
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The seed's Y-junction sweep was 20 index-addressed numbers a point, worked out by hand
// (tests/data/cases_v0, as released); it is now four pairs of parameters over a base case that
// works out the rest. Each point must give the very same case: every number equal, the same
// particles. Compared on the engine's view (to_config) and on the scene it builds.
TEST(Expressions, TheParameterizedYJunctionSweepGivesTheCasesOfTheIndexedOne) {
  const std::string dir = SPH_TESTS_DIR "/data/cases_v0/";
  const auto old_base = sph::caselib::parse_case(slurp(dir + "y_junction_2d.yaml"));
  const auto new_base = sph::caselib::parse_case(slurp(SPH_CASES_DIR "/y_junction_2d.yaml"));
  struct Pair { const char* oil; const char* water; };
  const Pair pairs[] = {{"0.085", "0.16"}, {"0.25", "0.20"}, {"0.65", "0.16"}, {"0.085", "1.00"}};
  // The old sweep's points, in its order (cases 1, 2, 4, 3).
  const auto old_sweep = slurp(dir + "y_junction_regime_map.yaml");
  std::vector<std::vector<std::pair<std::string, std::string>>> old_points;
  std::istringstream lines(old_sweep);
  for (std::string line; std::getline(lines, line);) {
    const auto colon = line.find(": ");
    const auto dash = line.find("  - ");
    if (line.rfind("  - ", 0) == 0) old_points.emplace_back();
    if (old_points.empty() || colon == std::string::npos) continue;
    std::string key = line.substr(0, colon);
    key.erase(0, key.find_first_not_of(" -"));
    std::string value = line.substr(colon + 2);
    value = value.substr(0, value.find(' '));
    old_points.back().emplace_back(key, value);
    (void)dash;
  }
  ASSERT_EQ(old_points.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    ASSERT_EQ(old_points[k].size(), 20u) << "point " << k;
    auto was = old_base;
    for (const auto& [path, value] : old_points[k]) sph::caselib::set_field(was, path, value);
    auto now = new_base;
    sph::caselib::set_field(now, "U_oil", pairs[k].oil);
    sph::caselib::set_field(now, "U_water", pairs[k].water);
    const auto a = sph::caselib::to_config(was), b = sph::caselib::to_config(now);
    ASSERT_EQ(a.fluid.size(), b.fluid.size());
    for (std::size_t i = 0; i < a.fluid.size(); ++i)
      for (int d = 0; d < 3; ++d) {
        EXPECT_DOUBLE_EQ(a.fluid[i].box.min[d], b.fluid[i].box.min[d]) << "point " << k << " fluid_blocks[" << i << "]";
        EXPECT_DOUBLE_EQ(a.fluid[i].box.max[d], b.fluid[i].box.max[d]) << "point " << k << " fluid_blocks[" << i << "]";
        EXPECT_DOUBLE_EQ(a.fluid[i].velocity[d], b.fluid[i].velocity[d]) << "point " << k << " fluid_blocks[" << i << "]";
      }
    // The walls as released, and after them the two wedges added where the legs meet the duct;
    // the splitter (walls[18]) was made taller to close a hole (case_file_test.cpp).
    ASSERT_EQ(a.walls.size() + 2, b.walls.size());
    for (std::size_t i = 0; i < a.walls.size(); ++i)
      for (int d = 0; d < 3; ++d) {
        if (i == 18 && d == 1) continue;
        EXPECT_DOUBLE_EQ(a.walls[i].box.min[d], b.walls[i].box.min[d]) << "point " << k << " walls[" << i << "]";
        EXPECT_DOUBLE_EQ(a.walls[i].box.max[d], b.walls[i].box.max[d]) << "point " << k << " walls[" << i << "]";
        EXPECT_DOUBLE_EQ(a.walls[i].motion.velocity[d], b.walls[i].motion.velocity[d]) << "point " << k << " walls[" << i << "]";
      }
    for (std::size_t p = 0; p < 2; ++p) EXPECT_DOUBLE_EQ(a.phases[p].c0, b.phases[p].c0) << "point " << k;
    EXPECT_DOUBLE_EQ(a.open_boundary.inlet_x, b.open_boundary.inlet_x) << "point " << k;
    EXPECT_DOUBLE_EQ(a.end_time, b.end_time) << "point " << k;
    const auto sa = sph::build_scene(a, 1.2 * std::sqrt(2.0) * a.dp, sph::scene_sound_speeds(a));
    const auto sb = sph::build_scene(b, 1.2 * std::sqrt(2.0) * b.dp, sph::scene_sound_speeds(b));
    EXPECT_EQ(sa.count(std::uint8_t(sph::ParticleKind::kFluid)), sb.count(std::uint8_t(sph::ParticleKind::kFluid)))
        << "point " << k;
    EXPECT_EQ(sa.size() + 14, sb.size()) << "point " << k << ": the taller splitter and the two wedges";
  }
}

// Every case file a release accepted goes on validating (tests/data/cases_v0: the files as the
// parameters came, and two from before the enum values took their enum's prefix), each older
// enum name with a warning at its place naming the short name; `upgrade` rewrites each to the
// same case with nothing left to warn about, and the shipped cases are all upgraded.
TEST(CaseNames, OldCaseFilesStillValidateAndUpgradeToTheSameCase) {
  const std::string dir = SPH_TESTS_DIR "/data/cases_v0/";
  for (const char* f : {"y_junction_2d.yaml", "duct_inlet_2d.yaml", "dam_break_2d_before_lint.yaml",
                        "duct_periodic_2d_before_lint.yaml"}) {
    const std::string text = slurp(dir + f);
    sph::caselib::CaseWarnings warnings;
    const auto c = sph::caselib::parse_case(text, nullptr, &warnings);
    EXPECT_TRUE(sph::caselib::validate(c).empty()) << f;
    EXPECT_GE(warnings.size(), 1u) << f;
    for (const auto& w : warnings) {
      EXPECT_GT(w.at.line, 0) << f;
      EXPECT_NE(w.at.reason.find("write " + w.write), std::string::npos) << w.to_string();
    }
    sph::caselib::CaseWarnings left;
    auto upgraded = sph::caselib::parse_case(sph::caselib::upgraded_case_text(text, warnings), nullptr, &left);
    EXPECT_TRUE(left.empty()) << f << ": " << (left.empty() ? "" : left[0].to_string());
    EXPECT_EQ(upgraded.case_format(), sph::caselib::kCaseFormat) << f;
    upgraded.clear_case_format();
    EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(upgraded, c)) << f;
  }
  for (const auto& e : std::filesystem::recursive_directory_iterator(SPH_CASES_DIR)) {
    if (e.path().extension() != ".yaml" || e.path().parent_path().filename() == "sweeps") continue;
    sph::caselib::CaseWarnings warnings;
    (void)sph::caselib::load_case_file(e.path().string(), nullptr, &warnings);
    EXPECT_TRUE(warnings.empty()) << e.path() << ": " << (warnings.empty() ? "" : warnings[0].to_string());
  }
}

// Short names in every letter case, the wire names and an older release's are read as the same
// value; a wrong name lists the short names, never the unspecified zero, with the nearest one.
TEST(CaseNames, EnumValuesByTheirShortNamesWithDidYouMean) {
  const std::string base = "name: t\ndimensions: 2\nparticle_spacing: 0.02\n"
                           "fluid: { density: 1000, viscosity: { artificial: { alpha: 0.05 } } }\ngravity: { y: -9.81 }\n"
                           "fluid_blocks: [ { box: { min: { x: 0, y: 0 }, max: { x: 1, y: 0.5 } } } ]\n"
                           "time: { end_time: 0.1 }\n";
  for (const char* name : {"cubic_spline", "CUBIC_SPLINE", "KERNEL_CUBIC_SPLINE", "2"}) {
    sph::caselib::CaseWarnings w;
    const auto c = sph::caselib::parse_case(base + "smoothing: { kernel: " + name + " }\n", nullptr, &w);
    EXPECT_EQ(c.smoothing().kernel(), sph::v1::KERNEL_CUBIC_SPLINE) << name;
    EXPECT_EQ(w.size(), std::string(name) == "cubic_spline" ? 0u : 1u) << name;
  }
  const auto c = sph::caselib::parse_case(base + "shifting: { mode: SHIFTING_FULL }\n"
                                              "containers: [ { inner: { min: { x: 0, y: 0 }, max: { x: 1, y: 1 } }, walls: [X_MIN, y_min] } ]\n");
  EXPECT_EQ(c.shifting().mode(), sph::v1::SHIFTING_MODE_FULL);
  EXPECT_EQ(c.containers(0).walls(0), sph::v1::SIDE_X_MIN);
  EXPECT_EQ(c.containers(0).walls(1), sph::v1::SIDE_Y_MIN);
  for (const char* wrong : {"KERNEL_WENDLAND", "wendland", "KERNEL_UNSPECIFIED", "unspecified"}) {
    try {
      (void)sph::caselib::parse_case(base + "smoothing: { kernel: " + wrong + " }\n");
      FAIL() << wrong << " accepted";
    } catch (const sph::caselib::CaseError& e) {
      ASSERT_EQ(e.errors().size(), 1u) << e.what();
      EXPECT_EQ(e.errors()[0].reason.find("is not one of wendland_c2, cubic_spline"), 0u) << e.what();
      EXPECT_EQ(std::string(e.errors()[0].reason).find("unspecified"), std::string::npos) << e.what();
    }
  }
  try {
    (void)sph::caselib::parse_case(base + "smoothing: { kernel: wendland }\n");
  } catch (const sph::caselib::CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean wendland_c2?"), std::string::npos) << e.what();
    EXPECT_EQ(e.errors()[0].line, 8);
  }
  // An override takes the same names.
  auto o = sph::caselib::parse_case(base);
  sph::caselib::set_field(o, "smoothing.kernel", "cubic_spline");
  EXPECT_EQ(o.smoothing().kernel(), sph::v1::KERNEL_CUBIC_SPLINE);
  EXPECT_THROW(sph::caselib::set_field(o, "smoothing.kernel", "cubic"), sph::caselib::CaseError);
  // A number field's wrong value, in words, without protobuf's type names; with the others.
  try {
    (void)sph::caselib::parse_case(base + "stability: { max_density_error: -1 }\nshifting: { coefficient: abc }\n");
    FAIL() << "accepted";
  } catch (const sph::caselib::CaseError& e) {
    EXPECT_EQ(std::string(e.what()).find("TYPE_"), std::string::npos) << e.what();
    EXPECT_EQ(e.errors().size(), 2u) << e.what();
  }
}

}  // namespace
