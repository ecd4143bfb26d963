// Case files: parsing YAML and JSON, overrides, and every kind of bad input refused with the
// field's path, the value and the reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include <cmath>
#include <filesystem>
#include <string>

#include "sph/driver/run.hpp"
#include "sph/model/particles.hpp"
#include "sph/scene/scene_builder.hpp"
#include "sph/caselib/case_file.hpp"
#include "good_case.hpp"

namespace {

const char* const kGood = sph::test::kGoodCase;

// The first error's path for a case with one field changed.
std::vector<sph::caselib::FieldError> errors_with(const std::string& path, const std::string& value) {
  auto c = sph::caselib::parse_case(kGood);
  sph::caselib::set_field(c, path, value);
  return sph::caselib::validate(c);
}

bool has_error(const std::vector<sph::caselib::FieldError>& e, const std::string& path) {
  for (const auto& x : e)
    if (x.path == path) return true;
  return false;
}

TEST(CaseFile, GoodCaseTranslates) {
  const auto c = sph::caselib::parse_case(kGood);
  EXPECT_TRUE(sph::caselib::validate(c).empty());
  const sph::SimulationConfig cfg = sph::caselib::to_config(c);
  EXPECT_EQ(cfg.dims, 2);
  EXPECT_DOUBLE_EQ(cfg.dp, 0.02);
  EXPECT_EQ(cfg.viscosity, sph::ViscosityType::kArtificial);
  EXPECT_DOUBLE_EQ(cfg.alpha, 0.05);
  EXPECT_DOUBLE_EQ(cfg.c0_factor, 10);  // default
  EXPECT_TRUE(cfg.fluid[0].hydrostatic);  // default with gravity
  ASSERT_EQ(cfg.containers.size(), 1u);
  EXPECT_TRUE(cfg.containers[0].sides[0] && cfg.containers[0].sides[1] && cfg.containers[0].sides[2]);
  EXPECT_FALSE(cfg.containers[0].sides[3]);
}

TEST(CaseFile, JsonAndCamelCaseAreAccepted) {
  const auto c = sph::caselib::parse_case(
      R"({"dimensions": 2, "particleSpacing": 0.02, "fluid": {"density": 1000, "soundSpeed": 20,
          "viscosity": {"laminar": {"kinematicViscosity": 1e-6}}},
          "fluidBlocks": [{"box": {"min": {}, "max": {"x": 1, "y": 1}}}], "time": {"endTime": 1}})");
  EXPECT_TRUE(sph::caselib::validate(c).empty());
  EXPECT_EQ(sph::caselib::to_config(c).viscosity, sph::ViscosityType::kLaminar);
}

TEST(CaseFile, SyntaxAndSchemaErrorsNameTheField) {
  EXPECT_THROW(sph::caselib::parse_case("dimensions: [2"), sph::caselib::CaseError);
  EXPECT_THROW(sph::caselib::parse_case("- 1\n- 2"), sph::caselib::CaseError);
  try {
    sph::caselib::parse_case("dimensions: 2\nfluid: { densty: 1000 }\n");
    FAIL() << "an unknown field must be refused";
  } catch (const sph::caselib::CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("densty"), std::string::npos) << e.what();
  }
  try {
    sph::caselib::parse_case("dimensions: two\n");
    FAIL() << "a string for an int must be refused";
  } catch (const sph::caselib::CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("dimensions"), std::string::npos) << e.what();
  }
  try {
    sph::caselib::parse_case("smoothing: { kernel: KERNEL_GAUSSIAN }\n");
    FAIL() << "an unknown enum must be refused";
  } catch (const sph::caselib::CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("kernel"), std::string::npos) << e.what();
  }
}

TEST(CaseFile, BadValuesNameFieldValueAndReason) {
  EXPECT_TRUE(has_error(errors_with("dimensions", "4"), "dimensions"));
  EXPECT_TRUE(has_error(errors_with("particle_spacing", "-0.01"), "particle_spacing"));
  EXPECT_TRUE(has_error(errors_with("fluid.density", "0"), "fluid.density"));
  EXPECT_TRUE(has_error(errors_with("fluid.gamma", "0.5"), "fluid.gamma"));
  EXPECT_TRUE(has_error(errors_with("fluid.viscosity.artificial.alpha", "-1"), "fluid.viscosity.artificial.alpha"));
  EXPECT_TRUE(has_error(errors_with("fluid_blocks[0].box.max.y", "0"), "fluid_blocks[0].box.max.y"));
  EXPECT_TRUE(has_error(errors_with("fluid_blocks[0].box.max.y", "0.01"), "fluid_blocks[0].box.max.y"));  // < dp
  EXPECT_TRUE(has_error(errors_with("fluid_blocks[0].velocity.z", "1"), "fluid_blocks[0].velocity.z"));   // 2D
  EXPECT_TRUE(has_error(errors_with("containers[0].walls", "[SIDE_Z_MIN]"), "containers[0].walls[0]"));
  EXPECT_TRUE(has_error(errors_with("time.end_time", "0"), "time.end_time"));
  EXPECT_TRUE(has_error(errors_with("time.cfl", "2"), "time.cfl"));
  EXPECT_TRUE(has_error(errors_with("stability.max_density_error", "1.5"), "stability.max_density_error"));
  EXPECT_TRUE(has_error(errors_with("name", "\"a b\""), "name"));
  EXPECT_TRUE(has_error(errors_with("domain.periodic_x", "true"), "domain.box"));  // periodic needs a box
  EXPECT_TRUE(has_error(errors_with("gravity.y", "0"), "fluid.sound_speed"));      // c0 cannot be scaled
  const auto e = errors_with("fluid.density", "-5");
  ASSERT_FALSE(e.empty());
  EXPECT_EQ(e[0].to_string(), "fluid.density = -5: must be > 0");
}

TEST(CaseFile, PeriodicLengthMustFitTheLatticeAndTheSupport) {
  auto c = sph::caselib::parse_case(kGood);
  sph::caselib::set_field(c, "domain.box", "{min: {x: 0, y: -0.5}, max: {x: 0.105, y: 2}}");
  sph::caselib::set_field(c, "domain.periodic_x", "true");
  const auto e = sph::caselib::validate(c);
  EXPECT_TRUE(has_error(e, "domain.box.max.x")) << (e.empty() ? "" : e[0].to_string());
}

TEST(CaseFile, ReferencesMustFitTheScene) {
  EXPECT_TRUE(has_error(errors_with("reference.couette.sample_times", "[0.05]"), "reference.couette"));
  EXPECT_TRUE(has_error(errors_with("reference.poiseuille.sample_times", "[0.5]"), "reference.poiseuille.sample_times[0]"));
  EXPECT_TRUE(has_error(errors_with("reference.dam_break_front.data", "[{t: -1, x: 1}]"),
                        "reference.dam_break_front.data[0].t"));
}

TEST(CaseFile, FluidMustNotOverlapWalls) {
  EXPECT_TRUE(has_error(errors_with("fluid_blocks[0].box.min.x", "-0.2"), "fluid_blocks[0].box.min.x"));
  auto c = sph::caselib::parse_case(kGood);
  sph::caselib::set_field(c, "walls[0].box", "{min: {x: 0.4, y: 0.2}, max: {x: 0.6, y: 0.4}}");
  EXPECT_TRUE(has_error(sph::caselib::validate(c), "fluid_blocks[0].box"));
  sph::caselib::set_field(c, "walls[0].box", "{min: {x: 0.4, y: 0.5}, max: {x: 0.6, y: 0.7}}");  // touching only
  EXPECT_FALSE(has_error(sph::caselib::validate(c), "fluid_blocks[0].box"));
}

const char* kTwoPhase = R"(
name: tp
dimensions: 2
particle_spacing: 0.02
phases:
  - { name: water, density: 998, viscosity: { artificial: { alpha: 0.01 } } }
  - { name: oil, density: 840, viscosity: { artificial: { alpha: 0.045 } } }
multiphase: { background_pressure: 100, surface_tension: 0.03 }
shifting: { mode: SHIFTING_MODE_FULL }
gravity: { y: -9.81 }
fluid_blocks:
  - { box: { min: { x: 0, y: 0 }, max: { x: 1, y: 0.2 } }, phase: 0 }
  - { box: { min: { x: 0, y: 0.2 }, max: { x: 1, y: 0.4 } }, phase: 1 }
containers: [ { inner: { min: { x: 0, y: 0 }, max: { x: 1, y: 1 } }, walls: [SIDE_X_MIN, SIDE_X_MAX, SIDE_Y_MIN] } ]
time: { end_time: 0.1 }
)";

std::vector<sph::caselib::FieldError> two_phase_errors_with(const std::string& path, const std::string& value) {
  auto c = sph::caselib::parse_case(kTwoPhase);
  sph::caselib::set_field(c, path, value);
  return sph::caselib::validate(c);
}

TEST(CaseFile, TwoPhaseCaseTranslates) {
  const auto c = sph::caselib::parse_case(kTwoPhase);
  EXPECT_TRUE(sph::caselib::validate(c).empty());
  const auto cfg = sph::caselib::to_config(c);
  ASSERT_TRUE(cfg.two_phase());
  EXPECT_DOUBLE_EQ(cfg.phases[1].rho0, 840);
  EXPECT_DOUBLE_EQ(cfg.phases[1].alpha, 0.045);
  EXPECT_EQ(cfg.fluid[1].phase, 1);
  EXPECT_DOUBLE_EQ(cfg.multiphase.surface_tension, 0.03);
  EXPECT_EQ(cfg.shifting.mode, sph::ShiftingMode::kFull);
  EXPECT_DOUBLE_EQ(cfg.shifting.coefficient, 2);  // default
}

TEST(CaseFile, BadTwoPhaseInputsNameTheirField) {
  EXPECT_TRUE(has_error(two_phase_errors_with("phases[1].density", "-1"), "phases[1].density"));
  EXPECT_TRUE(has_error(two_phase_errors_with("phases[1].viscosity", "{laminar: {kinematic_viscosity: 1e-6}}"),
                        "phases[1].viscosity"));  // one law for both
  EXPECT_TRUE(has_error(two_phase_errors_with("fluid_blocks[1].phase", "2"), "fluid_blocks[1].phase"));
  EXPECT_TRUE(has_error(two_phase_errors_with("multiphase.surface_tension", "-0.1"), "multiphase.surface_tension"));
  EXPECT_TRUE(has_error(two_phase_errors_with("multiphase.boundary_phase", "3"), "multiphase.boundary_phase"));
  EXPECT_TRUE(has_error(two_phase_errors_with("density_diffusion.kind", "DENSITY_DIFFUSION_KIND_MOLTENI"),
                        "density_diffusion.kind"));
  EXPECT_TRUE(has_error(two_phase_errors_with("fluid", "{density: 1000, viscosity: {artificial: {alpha: 0.1}}}"),
                        "fluid"));  // not both
  EXPECT_TRUE(has_error(two_phase_errors_with("shifting.coefficient", "20"), "shifting.coefficient"));
  EXPECT_TRUE(has_error(two_phase_errors_with("fluid_blocks[1].box.min.y", "0.1"), "fluid_blocks[1].box"));  // overlap
  EXPECT_FALSE(has_error(two_phase_errors_with("reference.droplet.sample_times", "[0.1]"), "reference.droplet"));
  // (σ > 0, two phases, 2D: accepted)
  EXPECT_TRUE(has_error(errors_with("reference.droplet.sample_times", "[0.1]"), "reference.droplet"));  // one phase
  EXPECT_TRUE(has_error(errors_with("fluid_blocks[0].phase", "1"), "fluid_blocks[0].phase"));  // one fluid
  EXPECT_TRUE(has_error(errors_with("multiphase.surface_tension", "0.1"), "multiphase"));     // needs phases
  EXPECT_TRUE(has_error(errors_with("fluid_blocks[0].sphere", "{center: {x: 0.5, y: 0.2}, radius: -1}"),
                        "fluid_blocks[0].sphere.radius"));
  EXPECT_TRUE(has_error(errors_with("fluid.viscosity", "{laminar_sps: {kinematic_viscosity: 1e-6, smagorinsky: 2}}"),
                        "fluid.viscosity.laminar_sps.smagorinsky"));
}

TEST(CaseFile, ToConfigThrowsWithAllErrors) {
  auto c = sph::caselib::parse_case(kGood);
  sph::caselib::set_field(c, "fluid.density", "-1");
  sph::caselib::set_field(c, "time.end_time", "-1");
  try {
    sph::caselib::to_config(c);
    FAIL();
  } catch (const sph::caselib::CaseError& e) {
    EXPECT_EQ(e.errors().size(), 2u);
  }
}

TEST(CaseFile, EveryShippedCaseIsValid) {
  int n = 0, examples = 0;
  for (const auto& f : std::filesystem::recursive_directory_iterator(SPH_CASES_DIR)) {
    if (f.path().extension() != ".yaml" || f.path().parent_path().filename() == "sweeps") continue;
    examples += f.path().parent_path().filename() == "examples";
    const auto c = sph::caselib::load_case_file(f.path().string());
    const auto e = sph::caselib::validate(c);
    EXPECT_TRUE(e.empty()) << f.path() << ": " << (e.empty() ? "" : e[0].to_string());
    ++n;
  }
  EXPECT_GE(n, 25);
  EXPECT_GE(examples, 8) << "cases/examples: one case per feature no reference case shows";
}

// Turned or cut blocks are checked on their particles only when the scene is built: every
// shipped case with such blocks builds, at its own resolution, with no pair closer than dp/2.
TEST(CaseFile, EveryShippedCaseWithTurnedOrCutBlocksBuilds) {
  int n = 0;
  for (const auto& f : std::filesystem::directory_iterator(SPH_CASES_DIR)) {
    if (f.path().extension() != ".yaml") continue;
    const auto cfg = sph::caselib::to_config(sph::caselib::load_case_file(f.path().string()));
    bool checked = false;
    for (const auto& b : cfg.fluid) checked = checked || b.rotation.active() || !b.cuts.empty();
    for (const auto& w : cfg.walls) checked = checked || w.rotation.active() || !w.cuts.empty();
    if (!checked) continue;
    EXPECT_NO_THROW(sph::build_scene(cfg, sph::smoothing_length(cfg.dims, cfg.dp, cfg.coefh), sph::scene_sound_speeds(cfg)))
        << f.path();
    ++n;
  }
  EXPECT_GE(n, 1);  // the Y-junction
}

// Can a fluid particle pass from `seed` to `probe` inside the window [x0, x1] × [y0, y1]
// between the walls? A point of a grid of dp/5 is open when no wall particle is within
// `gap` / 2 of it; a path of open points joins the two when some gap between wall particles on
// the way is wider than `gap`. A straight wall of rows dp apart closes at any gap over 1 dp.
bool passes(const sph::InitialParticles& scene, double dp, double x0, double x1, double y0, double y1,
            std::array<double, 2> seed, std::array<double, 2> probe, double gap) {
  const double h = dp / 5, r2 = gap * gap / 4;
  const int nx = int((x1 - x0) / h), ny = int((y1 - y0) / h);
  std::vector<char> open(std::size_t(nx) * ny, 1), seen(open.size(), 0);
  for (std::size_t k = 0; k < scene.size(); ++k) {
    if (scene.kind[k] != std::uint8_t(sph::ParticleKind::kBoundary)) continue;
    const double px = scene.pos[k][0], py = scene.pos[k][1];
    if (px < x0 - dp || px > x1 + dp || py < y0 - dp || py > y1 + dp) continue;
    for (int i = std::max(0, int((px - x0 - gap) / h)); i < std::min(nx, int((px - x0 + gap) / h) + 2); ++i)
      for (int j = std::max(0, int((py - y0 - gap) / h)); j < std::min(ny, int((py - y0 + gap) / h) + 2); ++j) {
        const double dx = x0 + i * h - px, dy = y0 + j * h - py;
        if (dx * dx + dy * dy < r2) open[std::size_t(i) * ny + j] = 0;
      }
  }
  const auto cell = [&](std::array<double, 2> p) { return std::size_t(int((p[0] - x0) / h)) * ny + int((p[1] - y0) / h); };
  std::vector<std::size_t> stack{cell(seed)};
  seen[stack[0]] = 1;
  while (!stack.empty()) {
    const std::size_t c = stack.back();
    stack.pop_back();
    if (c == cell(probe)) return true;
    const int i = int(c / ny), j = int(c % ny);
    for (auto [a, b] : {std::pair{i + 1, j}, {i - 1, j}, {i, j + 1}, {i, j - 1}}) {
      if (a < 0 || a >= nx || b < 0 || b >= ny) continue;
      const std::size_t n = std::size_t(a) * ny + b;
      if (open[n] && !seen[n]) seen[n] = 1, stack.push_back(n);
    }
  }
  return false;
}

// The Y-junction's walls hold its fluid: at each joint (the contraction plates, the mitred bends,
// the splitter, the legs' meeting with the duct) no gap from the fluid to the outside is wider
// than 1.2 dp. The GPU run of the seed's pairs lost particles through a 3 dp hole beside the
// splitter and 1.2-1.5 dp wedges where the legs meet the duct, and stopped (left_domain).
TEST(CaseFile, TheYJunctionsWallsHaveNoGapWiderThanOneAndAFifthSpacings) {
  const double dp = 5e-4, gap = 1.2 * dp;
  for (const std::string file : {"y_junction_2d.yaml", "y_junction_inlets_2d.yaml"}) {
    auto c = sph::caselib::load_case_file(std::string(SPH_CASES_DIR) + "/" + file);
    sph::caselib::set_field(c, "U_water", "0.16");
    const auto cfg = sph::caselib::to_config(c);
    ASSERT_EQ(cfg.dp, dp);
    const auto scene = sph::build_scene(cfg, sph::smoothing_length(cfg.dims, cfg.dp, cfg.coefh), sph::scene_sound_speeds(cfg));
    struct Joint { const char* name; double x0, x1, y0, y1; std::array<double, 2> seed, outside; };
    const Joint joints[] = {
        {"lower junction", -0.02, 0.02, -0.03, 0.0, {0.01, -0.005}, {0.01, -0.02}},
        {"upper junction", -0.02, 0.02, 0.0, 0.03, {0.01, 0.005}, {0.01, 0.02}},
        {"splitter", -0.03, 0.01, -0.01, 0.01, {0.005, 0.0}, {-0.02, 0.0}},
        {"lower bend", -0.095, -0.055, -0.1, -0.06, {-0.085, -0.0772}, {-0.06, -0.095}},
        {"upper bend", -0.095, -0.055, 0.06, 0.1, {-0.085, 0.0772}, {-0.06, 0.095}},
        {"lower plate", -0.21, -0.19, -0.1, -0.055, {-0.195, -0.0772}, {-0.195, -0.09}},
        {"upper plate", -0.21, -0.19, 0.055, 0.1, {-0.195, 0.0772}, {-0.195, 0.09}},
    };
    for (const auto& j : joints) {
      if (file != "y_junction_2d.yaml" && std::string(j.name).find("plate") != std::string::npos) continue;  // no reservoirs
      EXPECT_FALSE(passes(scene, dp, j.x0, j.x1, j.y0, j.y1, j.seed, j.outside, gap)) << file << ", " << j.name << ": a gap over 1.2 dp";
      // The finder itself: counting only gaps under 0.7 dp as closed, every wall is porous.
      EXPECT_TRUE(passes(scene, dp, j.x0, j.x1, j.y0, j.y1, j.seed, j.outside, 0.7 * dp)) << file << ", " << j.name;
    }
  }
  // The released geometry (tests/data/cases_v0) had the holes.
  const auto old_cfg = sph::caselib::to_config(sph::caselib::load_case_file(SPH_TESTS_DIR "/data/cases_v0/y_junction_2d.yaml"));
  const auto old_scene =
      sph::build_scene(old_cfg, sph::smoothing_length(old_cfg.dims, old_cfg.dp, old_cfg.coefh), sph::scene_sound_speeds(old_cfg));
  EXPECT_TRUE(passes(old_scene, dp, -0.03, 0.01, -0.01, 0.01, {0.005, 0.0}, {-0.02, 0.0}, 1.5 * dp)) << "the old splitter";
  EXPECT_TRUE(passes(old_scene, dp, -0.02, 0.02, -0.03, 0.0, {0.01, -0.005}, {0.01, -0.02}, gap)) << "the old junction";
}

// A block turned by 90° about its corner: the same lattice, each point turned; its velocity too.
TEST(CaseFile, TurnedBlocksTurnTheirLatticeAndVelocity) {
  auto c = sph::caselib::parse_case(kGood);
  c.clear_containers();
  sph::caselib::set_field(c, "fluid_blocks[0].box", "{min: {x: 0, y: 0}, max: {x: 0.2, y: 0.08}}");
  sph::caselib::set_field(c, "fluid_blocks[0].velocity", "{x: 1}");
  sph::caselib::set_field(c, "fluid_blocks[0].rotation", "{angle_deg: 90, pivot: {x: 0, y: 0}}");
  const auto cfg = sph::caselib::to_config(c);
  EXPECT_NEAR(cfg.fluid[0].velocity[0], 0, 1e-15);
  EXPECT_NEAR(cfg.fluid[0].velocity[1], 1, 1e-15);
  EXPECT_FALSE(cfg.fluid[0].hydrostatic);
  const auto scene = sph::build_scene(cfg, 0.03, 30.0);
  ASSERT_EQ(scene.size(), 40u);  // 10 × 4
  // The lattice point (0.01, 0.01) goes to (-0.01, 0.01); (0.19, 0.07) to (-0.07, 0.19).
  EXPECT_NEAR(scene.pos[0][0], -0.01, 1e-12);
  EXPECT_NEAR(scene.pos[0][1], 0.01, 1e-12);
  EXPECT_NEAR(scene.pos[39][0], -0.07, 1e-12);
  EXPECT_NEAR(scene.pos[39][1], 0.19, 1e-12);
}

TEST(CaseFile, TurnedBlocksThatOverlapAreRefused) {
  auto c = sph::caselib::parse_case(kGood);
  // A wall turned 45° through the fluid: the box checks cannot see it; the scene builder does.
  sph::caselib::set_field(c, "walls", "[{box: {min: {x: 0.2, y: 0.2}, max: {x: 0.8, y: 0.26}}, rotation: {angle_deg: 45, pivot: {x: 0.5, y: 0.23}}}]");
  const auto cfg = sph::caselib::to_config(c);
  try {
    sph::build_scene(cfg, 0.03, 30.0);
    FAIL() << "overlap not found";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("overlap"), std::string::npos) << e.what();
  }
}

// A mitred 45° bend: a horizontal leg and a turned leg, each cut by the bisecting plane from its
// own side. Nothing doubled at the seam (no pair closer than 0.6·dp) and nothing lost (the count
// within one seam row of the two legs' area over dp²).
TEST(CaseFile, CutBlocksMeetAtAMitreWithoutOverlapOrHole) {
  auto c = sph::caselib::parse_case(kGood);
  c.clear_containers();
  c.set_particle_spacing(0.01);
  // The horizontal leg (y in [0, 0.1]) ends at x = 1; the turned leg starts there and rises at
  // 45°. The mitre plane passes through the centreline's corner (1, 0.05) with normal along
  // the bisector of (1, 0) and (cos 45°, sin 45°), i.e. at 22.5°.
  const double a = 22.5 * 3.14159265358979323846 / 180, nx = std::cos(a), ny = std::sin(a);
  const std::string cut_up = "[{point: {x: 1, y: 0.05}, normal: {x: " + std::to_string(nx) + ", y: " + std::to_string(ny) + "}}]";
  const std::string cut_back = "[{point: {x: 1, y: 0.05}, normal: {x: " + std::to_string(-nx) + ", y: " + std::to_string(-ny) + "}}]";
  sph::caselib::set_field(c, "fluid_blocks", "[{box: {min: {x: 0, y: 0}, max: {x: 1.1, y: 0.1}}, cuts: " + cut_back +
                                              "}, {box: {min: {x: 0.9, y: 0}, max: {x: 2, y: 0.1}}, rotation: {angle_deg: 45, pivot: {x: 1, y: 0.05}}, cuts: " +
                                              cut_up + "}]");
  ASSERT_TRUE(sph::caselib::validate(c).empty()) << sph::caselib::validate(c)[0].to_string();
  const auto cfg = sph::caselib::to_config(c);
  EXPECT_FALSE(cfg.fluid[0].hydrostatic) << "a cut block starts at ρ0";
  const auto scene = sph::build_scene(cfg, 0.013, 30.0);  // throws on any pair closer than dp/2
  double closest = 1e9;
  for (std::size_t i = 0; i < scene.size(); ++i)
    for (std::size_t j = i + 1; j < scene.size(); ++j)
      closest = std::min(closest, std::hypot(scene.pos[i][0] - scene.pos[j][0], scene.pos[i][1] - scene.pos[j][1]));
  EXPECT_GE(closest, 0.6 * 0.01 - 1e-12);
  // Area of the two legs: 1 m + 1 m of centreline (the mitre adds and removes equal triangles)
  // × 0.1 m; the seam loses at most one row (10 particles), the margins about 0.6 of one.
  EXPECT_NEAR(double(scene.size()), 2000.0, 12.0);
  EXPECT_TRUE(has_error(errors_with("fluid_blocks[0].cuts", "[{point: {x: 0.5}, normal: {}}]"), "fluid_blocks[0].cuts[0].normal"));
  EXPECT_TRUE(has_error(errors_with("walls", "[{box: {min: {x: 0, y: -0.04}, max: {x: 1, y: 0}}, cuts: [{normal: {z: 1}}]}]"),
                        "walls[0].cuts[0].normal.z"));
}

TEST(CaseFile, InclinationTurnsGravity) {
  auto c = sph::caselib::parse_case(kGood);
  c.set_inclination_deg(90);
  auto cfg = sph::caselib::to_config(c);
  EXPECT_NEAR(cfg.gravity[0], -9.81, 1e-12) << "vertical: gravity against the flow along x";
  EXPECT_NEAR(cfg.gravity[1], 0, 1e-12);
  c.set_inclination_deg(30);
  cfg = sph::caselib::to_config(c);
  EXPECT_NEAR(cfg.gravity[0], -9.81 * 0.5, 1e-12);
  EXPECT_NEAR(cfg.gravity[1], -9.81 * std::sqrt(3.0) / 2, 1e-12);
  EXPECT_TRUE(has_error(errors_with("inclination_deg", "120"), "inclination_deg"));
  EXPECT_TRUE(has_error(errors_with("fluid_blocks[0].rotation", "{angle_deg: 400}"), "fluid_blocks[0].rotation.angle_deg"));
  auto s = sph::caselib::parse_case(kGood);
  sph::caselib::set_field(s, "fluid_blocks[0].sphere", "{center: {x: 0.5, y: 0.2}, radius: 0.1}");
  sph::caselib::set_field(s, "fluid_blocks[0].rotation", "{angle_deg: 10}");
  EXPECT_TRUE(has_error(sph::caselib::validate(s), "fluid_blocks[0].rotation"));
}

// sphere.stretch: the drop of cases/droplet_2d.yaml made an ellipse of semi-axes 1.2 R and R/1.2
// (the area of the circle) holds π a b / dp² particles, and with its outside block the box is
// still filled once; a stretch of 0 or below names its axis.
TEST(CaseFile, StretchedSphereIsAnEllipse) {
  auto c = sph::caselib::load_case_file(std::string(SPH_CASES_DIR) + "/droplet_2d.yaml");
  for (const char* b : {"fluid_blocks[0]", "fluid_blocks[1]"})
    sph::caselib::set_field(c, std::string(b) + ".sphere.stretch", "{x: 1.2, y: 0.8333333333}");
  const auto cfg = sph::caselib::to_config(c);
  EXPECT_DOUBLE_EQ(cfg.fluid[1].sphere.stretch[0], 1.2);
  const auto scene = sph::build_scene(cfg, sph::smoothing_length(cfg.dims, cfg.dp, cfg.coefh), sph::scene_sound_speeds(cfg));
  std::size_t drop = 0;
  double xmax = 0, ymax = 0;
  for (std::size_t i = 0; i < scene.size(); ++i)
    if (scene.phase[i] == 1) {
      ++drop;
      xmax = std::max(xmax, std::abs(scene.pos[i][0] - 0.005));
      ymax = std::max(ymax, std::abs(scene.pos[i][1] - 0.005));
    }
  const double area = 3.14159265358979323846 * 0.0025 * 0.0025;
  EXPECT_NEAR(double(drop) * cfg.dp * cfg.dp, area, 0.02 * area);
  EXPECT_NEAR(xmax, 1.2 * 0.0025, cfg.dp);
  EXPECT_NEAR(ymax, 0.0025 / 1.2, cfg.dp);
  EXPECT_EQ(scene.size(), std::size_t(std::lround(0.01 / cfg.dp) * std::lround(0.01 / cfg.dp)));
  EXPECT_TRUE(has_error(errors_with("fluid_blocks[0].sphere", "{center: {x: 0.5, y: 0.2}, radius: 0.1, stretch: {x: 0, y: 1}}"),
                        "fluid_blocks[0].sphere.stretch.x"));
  EXPECT_TRUE(has_error(errors_with("fluid_blocks[0].sphere", "{center: {x: 0.5, y: 0.2}, radius: 0.1, stretch: {x: 1, y: -2}}"),
                        "fluid_blocks[0].sphere.stretch.y"));
}

// open_boundaries: each bad field named; the shipped channel translates to planes and bands.
TEST(CaseFile, OpenBoundariesAreCheckedAndTranslated) {
  const auto path = std::string(SPH_CASES_DIR) + "/channel_inlet_2d.yaml";
  auto good = sph::caselib::load_case_file(path);
  const auto cfg = sph::caselib::to_config(good);
  ASSERT_TRUE(cfg.open_boundary.enabled);
  EXPECT_DOUBLE_EQ(cfg.open_boundary.outlet_x, 0.04);
  ASSERT_EQ(cfg.open_boundary.inlet.size(), 1u);
  EXPECT_DOUBLE_EQ(cfg.open_boundary.inlet[0].velocity, 0.1);
  EXPECT_DOUBLE_EQ(cfg.open_boundary.inlet[0].section.max[1], 0.01);
  EXPECT_DOUBLE_EQ(cfg.open_boundary.spares, 0.3);
  auto bad = [&](const std::string& field, const std::string& value, const std::string& expect) {
    auto c = sph::caselib::load_case_file(path);
    sph::caselib::set_field(c, field, value);
    const auto e = sph::caselib::validate(c);
    std::string got;
    for (const auto& x : e) got += " [" + x.path + ": " + x.reason + "]";
    EXPECT_TRUE(has_error(e, expect)) << field << " = " << value << " should be refused at " << expect << "; got" << got;
  };
  bad("open_boundaries.outlet_x", "-0.01", "open_boundaries.outlet_x");
  bad("open_boundaries.layers", "40", "open_boundaries.layers");
  bad("open_boundaries.spares", "101", "open_boundaries.spares");
  bad("open_boundaries.inlet[0].velocity", "-0.1", "open_boundaries.inlet[0].velocity");
  bad("open_boundaries.inlet[0].phase", "1", "open_boundaries.inlet[0].phase");
  bad("open_boundaries.inlet[0].max", "-1", "open_boundaries.inlet[0].max");
  bad("domain.periodic_x", "true", "domain.periodic_x");
  bad("domain.box.max.x", "0.041", "domain.box.max.x");  // no room for the outlet buffer (2 mm)
  bad("domain.box.min.x", "-0.001", "domain.box.min.x");
  bad("open_boundaries.inlet_x", "nan", "open_boundaries.inlet_x");     // never read as 0
  bad("open_boundaries.inlet[0].velocity", ".inf", "open_boundaries.inlet[0].velocity");
  bad("open_boundaries.inlet[0].fluctuation", "0.5", "open_boundaries.inlet[0].fluctuation");  // at most 0.3
  bad("open_boundaries.inlet[0].fluctuation", "0.05", "open_boundaries.inlet[0].fluctuation_period");  // no period
  {
    // Two bands of one phase that fluctuate differently: refused at the second, naming the first.
    auto c = sph::caselib::load_case_file(path);
    sph::caselib::set_field(c, "open_boundaries.inlet[0].max", "0.005");
    sph::caselib::set_field(c, "open_boundaries.inlet[1]", "{min: 0.005, max: 0.01, velocity: 0.1}");
    sph::caselib::set_field(c, "open_boundaries.inlet[0].fluctuation", "0.05");
    sph::caselib::set_field(c, "open_boundaries.inlet[0].fluctuation_period", "0.1");
    const auto e = sph::caselib::validate(c);
    ASSERT_TRUE(has_error(e, "open_boundaries.inlet[1].fluctuation"));
    for (const auto& x : e)
      if (x.path == "open_boundaries.inlet[1].fluctuation")
        EXPECT_EQ(x.reason, "must match inlet[0] of the same phase: 0.05 (period 0.1 s)");
    sph::caselib::set_field(c, "open_boundaries.inlet[1].fluctuation", "0.05");
    sph::caselib::set_field(c, "open_boundaries.inlet[1].fluctuation_period", "0.1");
    EXPECT_FALSE(has_error(sph::caselib::validate(c), "open_boundaries.inlet[1].fluctuation"));
    const auto f = sph::caselib::to_config(c);
    EXPECT_DOUBLE_EQ(f.open_boundary.inlet[1].fluctuation, 0.05);
    EXPECT_DOUBLE_EQ(f.open_boundary.inlet[1].fluctuation_period, 0.1);
  }
  // An outlet alone (the Y-junction's): no bands, accepted and translated with none; a
  // developed-channel reference, which needs the inlet's flux, is then refused.
  const auto yj = sph::caselib::to_config(sph::caselib::load_case_file(std::string(SPH_CASES_DIR) + "/y_junction_2d.yaml"));
  ASSERT_TRUE(yj.open_boundary.enabled);
  EXPECT_TRUE(yj.open_boundary.inlet.empty());
  EXPECT_DOUBLE_EQ(yj.open_boundary.outlet_x, 3.0);
  auto no_bands = sph::caselib::load_case_file(path);
  no_bands.mutable_open_boundaries()->clear_inlet();
  EXPECT_TRUE(has_error(sph::caselib::validate(no_bands), "reference.developed_channel"));
}

}  // namespace

// Overrides and case texts a hostile or careless client may send: each refused with its path and
// why, within the limits of case_file.hpp, never by crashing, looping or allocating without end.
sph::caselib::CaseError override_error(const std::string& path, const std::string& value) {
  auto c = sph::caselib::parse_case(kGood);
  try {
    sph::caselib::set_field(c, path, value);
  } catch (const sph::caselib::CaseError& e) {
    return e;
  }
  ADD_FAILURE() << path << " = " << value.substr(0, 40) << " was accepted";
  return sph::caselib::CaseError({});
}

TEST(CaseFileBounds, ListIndicesAreWholeNumbersUpToTheNextItem) {
  for (const char* p : {"fluid_blocks[-1]", "fluid_blocks[-1].velocity.x", "fluid_blocks[-2].velocity.x",
                        "fluid_blocks[1e3].velocity.x", "fluid_blocks[300000000].velocity.x",
                        "fluid_blocks[2].velocity.x", "fluid_blocks[].velocity.x", "[0]", "fluid_blocks[0"}) {
    const auto e = override_error(p, "1");
    ASSERT_EQ(e.errors().size(), 1u) << p;
    EXPECT_EQ(e.errors()[0].path, p);
  }
  // Index 1 of a one-block list adds a block; index 0 changes the one there.
  auto c = sph::caselib::parse_case(kGood);
  sph::caselib::set_field(c, "fluid_blocks[0].velocity.x", "0.5");
  sph::caselib::set_field(c, "fluid_blocks[1].box", "{min: {x: 0, y: 0.6}, max: {x: 0.2, y: 0.8}}");
  ASSERT_EQ(c.fluid_blocks_size(), 2);
  EXPECT_EQ(c.fluid_blocks(0).velocity().x(), 0.5);
}

TEST(CaseFileBounds, PathsAreBoundedInLengthAndSteps) {
  std::string deep;
  for (int i = 0; i < 1'000'000; ++i) deep += "a.";
  deep += "b";
  EXPECT_NE(std::string(override_error(deep, "1").what()).find("at most 256"), std::string::npos);
  std::string many;
  for (int i = 0; i < 20; ++i) many += "a.";
  many += "b";
  EXPECT_NE(std::string(override_error(many, "1").what()).find("steps"), std::string::npos);
  for (const char* p : {"", ".", "time.", "a..b", "time.end time", "x-y"}) override_error(p, "1");
}

TEST(CaseFileBounds, AliasExpansionIsBounded) {
  // Nine levels of ten: 10^9 values from 1 KB of text.
  std::string laughs = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  for (char k = 'b'; k <= 'j'; ++k) {
    const char prev = char(k - 1);
    laughs += std::string(1, k) + ": &" + k + " [";
    for (int i = 0; i < 10; ++i) laughs += std::string(i ? ", " : "") + "*" + prev;
    laughs += "]\n";
  }
  EXPECT_LT(laughs.size(), 1200u);
  try {
    (void)sph::caselib::parse_case(laughs);
    ADD_FAILURE() << "billion laughs accepted";
  } catch (const sph::caselib::CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("expands to more than"), std::string::npos) << e.what();
  }
  // The same as an override's value.
  EXPECT_NE(std::string(override_error("name", laughs).what()).find("expands to more than"), std::string::npos);
  // An alias inside its own anchor is a cycle.
  try {
    (void)sph::caselib::parse_case("x: &x {y: *x}\n");
    ADD_FAILURE() << "recursive alias accepted";
  } catch (const sph::caselib::CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("deeper than"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)sph::caselib::parse_case("? [a, b]\n: 1\n"), sph::caselib::CaseError);  // a list as a key
}

TEST(CaseFileBounds, ErrorsEchoAtMostAFewHundredBytesOfAValue) {
  const std::string huge(1 << 20, 'n');
  auto c = sph::caselib::parse_case(kGood);
  sph::caselib::set_field(c, "name", "'" + std::string(1000, 'n') + "'");
  const auto errors = sph::caselib::validate(c);
  ASSERT_TRUE(has_error(errors, "name"));
  try {
    (void)sph::caselib::to_config(c);
    ADD_FAILURE();
  } catch (const sph::caselib::CaseError& e) {
    EXPECT_LT(std::string(e.what()).size(), 600u);
  }
  // An unknown field of a megabyte: protobuf's message names it; the error stays small.
  try {
    (void)sph::caselib::parse_case(huge + ": 1\n");
    ADD_FAILURE();
  } catch (const sph::caselib::CaseError& e) {
    EXPECT_LT(std::string(e.what()).size(), 1000u);
  }
}

TEST(CaseFileBounds, ListsAreBounded) {
  std::string blocks = "[";
  for (int i = 0; i < 1001; ++i) blocks += std::string(i ? ", " : "") + "{box: {min: {x: 0, y: 0}, max: {x: 0.1, y: 0.1}}}";
  blocks += "]";
  auto c = sph::caselib::parse_case(kGood);
  sph::caselib::set_field(c, "fluid_blocks", blocks);
  EXPECT_TRUE(has_error(sph::caselib::validate(c), "fluid_blocks"));
}

// A reference sample at an output time that k · output_interval misses by rounding (3 × 0.1 is
// 0.30000000000000004): both the frame and the sample are taken, at one stop.
TEST(CaseFileRun, SampleTimesAndFrameTimesDoNotLoseEachOther) {
  auto c = sph::caselib::load_case_file(std::string(SPH_CASES_DIR) + "/couette_2d.yaml");
  sph::caselib::set_field(c, "particle_spacing", "1e-4");
  sph::caselib::set_field(c, "time.end_time", "0.5");
  sph::caselib::set_field(c, "reference.couette.sample_times", "[0.3, 0.5]");
  const auto out = std::filesystem::temp_directory_path() / "sph_frame_sample_times";
  std::filesystem::remove_all(out);
  sph::RunOptions o;
  o.out_dir = out.string();
  o.threads = 1;
  const sph::RunSummary s = sph::run_case(sph::caselib::to_config(c), o);
  ASSERT_EQ(s.status, sph::RunStatus::kCompleted);
  EXPECT_EQ(s.frames, 6) << "frames at 0, 0.1, ..., 0.5";
  EXPECT_FALSE(s.errors.empty());
  std::filesystem::remove_all(out);
}

// A key written twice in one map is refused with both places (YAML requires unique keys; the
// conversion took the last one silently), also when one is written in camelCase; a map field's
// keys likewise. Each duplicate is one error, beside the file's other errors.
TEST(CaseFileErrors, AKeyWrittenTwiceIsRefusedWithBothLines) {
  const std::string text =
      "name: t\n"
      "dimensions: 2\n"
      "particle_spacing: 0.02\n"
      "smoothing: { coef_h: 1.2, coefH: 1.5 }\n"
      "particle_spacing: 0.01\n";
  try {
    (void)sph::caselib::parse_case(text);
    FAIL() << "accepted";
  } catch (const sph::caselib::CaseError& e) {
    const auto& x = e.errors();
    ASSERT_EQ(x.size(), 2u) << e.what();
    EXPECT_EQ(x[0].path, "smoothing.coef_h");
    EXPECT_EQ(x[0].line, 4);
    EXPECT_NE(x[0].reason.find("written twice in one map: first at line 4, column 14"), std::string::npos) << x[0].reason;
    EXPECT_EQ(x[1].path, "particle_spacing");
    EXPECT_EQ(x[1].line, 5);
    EXPECT_EQ(x[1].column, 1);
    EXPECT_NE(x[1].reason.find("first at line 3, column 1"), std::string::npos) << x[1].reason;
  }
}

// Every structural problem of a file at once, each at its line and column, with the nearest
// field name for a typo and the choices for a bad enum name.
TEST(CaseFileErrors, EveryProblemAtOnceWithLineColumnAndSuggestion) {
  const std::string text =
      "name: t\n"
      "dimensions: 2\n"
      "particle_spacng: 0.02\n"
      "fluid: { density: 1000, viscosity: { artifical: { alpha: 0.05 } } }\n"
      "smoothing: { kernel: KERNEL_WENDLAND }\n"
      "time: { end_time: 0.1, integrator: [a] }\n";
  try {
    (void)sph::caselib::parse_case(text);
    FAIL() << "accepted";
  } catch (const sph::caselib::CaseError& e) {
    const auto& x = e.errors();
    ASSERT_EQ(x.size(), 4u) << e.what();
    EXPECT_EQ(x[0].path, "particle_spacng");
    EXPECT_EQ(x[0].line, 3);
    EXPECT_EQ(x[0].column, 1);
    EXPECT_NE(x[0].reason.find("did you mean `particle_spacing`?"), std::string::npos);
    EXPECT_EQ(x[1].path, "fluid.viscosity.artifical");
    EXPECT_EQ(x[1].line, 4);
    EXPECT_NE(x[1].reason.find("`artificial`"), std::string::npos);
    EXPECT_EQ(x[2].path, "smoothing.kernel");
    EXPECT_NE(x[2].reason.find("did you mean wendland_c2?"), std::string::npos) << x[2].reason;
    EXPECT_EQ(x[3].path, "time.integrator");
    EXPECT_EQ(x[3].line, 6);
  }
  // A rule's error on a field the file writes gets that field's place.
  sph::caselib::CaseLocations where;
  const auto c = sph::caselib::parse_case(std::string(kGood).replace(std::string(kGood).find("density: 1000"), 13,
                                                                  "density: -1"),
                                       &where);
  auto errors = sph::caselib::validate(c);
  sph::caselib::locate(errors, where);
  ASSERT_TRUE(has_error(errors, "fluid.density"));
  for (const auto& e : errors)
    if (e.path == "fluid.density") EXPECT_EQ(e.line, 5) << e.to_string();
}
