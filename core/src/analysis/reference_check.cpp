#include "sph/analysis/reference_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "sph/analysis/exact_solutions.hpp"
#include "sph/engine/particles.hpp"

namespace sph {
namespace {

bool fluid(const Frame& f, std::size_t i) { return f.kind[i] == std::int32_t(ParticleKind::kFluid); }

std::string time_key(const char* what, double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s_t%.4g", what, t);
  return buf;
}

// The fluid layer between the bottom and top of the fluid blocks (the validation cases have one).
void fluid_extent(const SimulationConfig& c, int axis, double& lo, double& hi) {
  if (c.fluid.empty()) throw std::invalid_argument("reference needs a fluid block");
  lo = c.fluid[0].box.min[axis];
  hi = c.fluid[0].box.max[axis];
  for (const auto& f : c.fluid) {
    lo = std::min(lo, f.box.min[axis]);
    hi = std::max(hi, f.box.max[axis]);
  }
}

// Relative L2 norm of a velocity component profile against an exact u(y).
template <class Exact>
double rel_l2_velocity(const Frame& f, int comp, int axis, Exact&& exact) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i < f.n; ++i) {
    if (!fluid(f, i)) continue;
    const double ue = exact(f.pos[3 * i + axis]);
    const double d = f.vel[3 * i + comp] - ue;
    num += d * d;
    den += ue * ue;
  }
  return den > 0 ? std::sqrt(num / den) : std::sqrt(num);
}

class HydrostaticCheck final : public ReferenceCheck {
 public:
  HydrostaticCheck(const SimulationConfig& c) : rho0_(c.rho0) {
    axis_ = c.dims - 1;  // vertical axis: y in 2D, z in 3D
    g_ = -c.gravity[axis_];
    if (g_ <= 0) throw std::invalid_argument("reference.hydrostatic needs gravity along -" +
                                             std::string(axis_ == 1 ? "y" : "z"));
    double lo;
    fluid_extent(c, axis_, lo, surface_);
    depth_ = surface_ - lo;
  }
  void sample(const Frame& f) override {
    double num = 0, den = 0, worst = 0;
    for (std::size_t i = 0; i < f.n; ++i) {
      if (!fluid(f, i)) continue;
      const double pe = exact::hydrostatic_pressure(rho0_, g_, surface_, f.pos[3 * i + axis_]);
      const double d = f.pressure[i] - pe;
      num += d * d;
      den += pe * pe;
      worst = std::max(worst, std::abs(d));
    }
    errs_[time_key("pressure_rel_l2", f.time)] = std::sqrt(num / den);
    errs_[time_key("pressure_max_abs_over_rho_g_H", f.time)] = worst / (rho0_ * g_ * depth_);
    last_l2_ = std::sqrt(num / den);
    last_max_ = worst / (rho0_ * g_ * depth_);
  }
  std::map<std::string, double> errors() const override {
    auto e = errs_;
    e["pressure_rel_l2"] = last_l2_;
    e["pressure_max_abs_over_rho_g_H"] = last_max_;
    return e;
  }

 private:
  double rho0_, g_, surface_, depth_;
  int axis_;
  double last_l2_ = 0, last_max_ = 0;
  std::map<std::string, double> errs_;
};

// Plane channel flows along x between walls normal to y: Poiseuille (body force) or Couette
// (moving plate). Reports the relative L2 error at each sample time and the largest of them.
class ChannelCheck final : public ReferenceCheck {
 public:
  ChannelCheck(const SimulationConfig& c, bool couette) : couette_(couette), nu_(c.nu) {
    if (c.viscosity != ViscosityType::kLaminar)
      throw std::invalid_argument("the channel references need viscosity.laminar");
    fluid_extent(c, 1, y0_, y1_);
    if (couette) {
      const WallBlock* plate = nullptr;
      for (const auto& w : c.walls)
        if (w.moving) plate = &w;
      if (!plate) throw std::invalid_argument("reference.couette needs a wall with motion (the sliding plate)");
      v_ = plate->motion.velocity[0];
      if (plate->box.min[1] < y0_) {
        throw std::invalid_argument("reference.couette: the moving plate must be the upper wall");
      }
    } else {
      f_ = c.gravity[0];
      if (f_ == 0) throw std::invalid_argument("reference.poiseuille needs a body force along x (gravity.x)");
    }
  }
  void sample(const Frame& f) override {
    const double L = y1_ - y0_;
    const double e = rel_l2_velocity(f, 0, 1, [&](double y) {
      const double s = std::clamp(y - y0_, 0.0, L);
      return couette_ ? exact::couette_velocity(s, f.time, L, v_, nu_)
                      : exact::poiseuille_velocity(s, f.time, L, f_, nu_);
    });
    errs_[time_key("velocity_rel_l2", f.time)] = e;
    worst_ = std::max(worst_, e);
  }
  std::map<std::string, double> errors() const override {
    auto e = errs_;
    e["velocity_rel_l2_max"] = worst_;
    return e;
  }

 private:
  bool couette_;
  double nu_, y0_ = 0, y1_ = 0, v_ = 0, f_ = 0, worst_ = 0;
  std::map<std::string, double> errs_;
};

class DamBreakCheck final : public ReferenceCheck {
 public:
  explicit DamBreakCheck(const SimulationConfig& c) : data_(c.reference.front_data) {
    if (data_.empty()) throw std::invalid_argument("reference.dam_break_front needs data points (t, x)");
  }
  void sample(const Frame& f) override {
    // Match the sample to the data point at this time.
    for (const auto& d : data_) {
      if (std::abs(d[0] - f.time) < 1e-9 * std::max(1.0, d[0])) {
        const double x = dam_break_front(f);
        errs_[time_key("front_x", f.time)] = x;
        sum_abs_ += std::abs(x - d[1]);
        max_abs_ = std::max(max_abs_, std::abs(x - d[1]));
        ++count_;
      }
    }
  }
  std::map<std::string, double> errors() const override {
    auto e = errs_;
    e["front_mean_abs_error_m"] = count_ ? sum_abs_ / count_ : 0;
    e["front_max_abs_error_m"] = max_abs_;
    e["front_points"] = count_;
    return e;
  }

 private:
  std::vector<std::array<double, 2>> data_;
  std::map<std::string, double> errs_;
  double sum_abs_ = 0, max_abs_ = 0;
  int count_ = 0;
};

}  // namespace

double dam_break_front(const Frame& f) {
  double x = -1e300;
  for (std::size_t i = 0; i < f.n; ++i)
    if (fluid(f, i)) x = std::max(x, f.pos[3 * i]);
  return x;
}

std::unique_ptr<ReferenceCheck> make_reference_check(const SimulationConfig& cfg, const ResolvedParams&) {
  switch (cfg.reference.kind) {
    case ReferenceKind::kNone: return nullptr;
    case ReferenceKind::kHydrostatic: return std::make_unique<HydrostaticCheck>(cfg);
    case ReferenceKind::kPoiseuille: return std::make_unique<ChannelCheck>(cfg, false);
    case ReferenceKind::kCouette: return std::make_unique<ChannelCheck>(cfg, true);
    case ReferenceKind::kDamBreakFront: return std::make_unique<DamBreakCheck>(cfg);
  }
  return nullptr;
}

}  // namespace sph
