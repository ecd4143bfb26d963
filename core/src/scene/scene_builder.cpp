#include "sph/scene/scene_builder.hpp"
#include "sph/scene/scene_scale.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sph/model/particles.hpp"
#include "sph/geometry/close_pairs.hpp"
#include "sph/physics/eos.hpp"

namespace sph {
namespace {

// Lattice points of a box: min + (i + 1/2) dp along each of the first `dims` axes. A box side
// that is not a whole number of dp (within 1e-6 dp) is rounded down.
template <class Fn>
void for_each_lattice_point(const Box& b, int dims, double dp, Fn&& fn) {
  std::array<long, 3> n{1, 1, 1};
  for (int d = 0; d < dims; ++d) {
    const double len = b.max[d] - b.min[d];
    n[d] = len > 0 ? long(std::floor(len / dp + 1e-6)) : 0;
  }
  for (long k = 0; k < n[2]; ++k)
    for (long j = 0; j < n[1]; ++j)
      for (long i = 0; i < n[0]; ++i) {
        Vec3d p{b.min[0] + (i + 0.5) * dp, b.min[1] + (j + 0.5) * dp, 0.0};
        if (dims == 3) p[2] = b.min[2] + (k + 0.5) * dp;
        fn(p);
      }
}

bool inside(const Box& b, const Vec3d& p, int dims) {
  for (int d = 0; d < dims; ++d)
    if (p[d] < b.min[d] || p[d] > b.max[d]) return false;
  return true;
}

// The weight of block f's fluid above p, per unit area: ρ_f |g| times the part of the block
// between p and its top (0 where p is above it). `g` has its periodic components removed: a body
// force along a periodic axis (a driven channel) builds no hydrostatic gradient.
// A block cut by a wave counts, for its weight, as the box cut at the wave's mean level.
double weight_above(const FluidBlock& f, const Vec3d& p, const Vec3d& g, double rho, int dims) {
  Box b = f.box;
  if (f.wave.wavelength > 0) {
    const int v = dims - 1;
    if (f.above_wave) b.min[v] = std::max(b.min[v], f.wave.level);
    else b.max[v] = std::min(b.max[v], f.wave.level);
  }
  double pr = 0;
  for (int d = 0; d < dims; ++d) {
    if (g[d] < 0) pr += rho * -g[d] * std::max(0.0, b.max[d] - std::max(p[d], b.min[d]));
    if (g[d] > 0) pr += rho * g[d] * std::max(0.0, std::min(p[d], b.max[d]) - b.min[d]);
  }
  return pr;
}

// Is p under block f, seen along gravity (within `margin` across it)?
bool under_column(const FluidBlock& f, const Vec3d& p, const Vec3d& g, int dims, double margin) {
  for (int d = 0; d < dims; ++d) {
    if (g[d] != 0) continue;
    if (p[d] < f.box.min[d] - margin || p[d] > f.box.max[d] + margin) return false;
  }
  return true;
}

// Turned blocks can overlap in ways the case's box checks cannot see: two particles closer than
// half a spacing would blow up at the first step.
// `parts`: the first particle of each part of the case, in order, with the part's name
// ("fluid_blocks[2]", "walls[7]"), so an overlap names the two parts as the case file does.
using ScenePart = std::pair<std::size_t, std::string>;
void check_no_overlap(const InitialParticles& out, std::size_t n, int dims, double dp, const std::vector<ScenePart>& parts) {
  auto part = [&](std::size_t k) {
    const auto it = std::upper_bound(parts.begin(), parts.end(), k, [](std::size_t i, const ScenePart& p) { return i < p.first; });
    return it == parts.begin() ? std::string("the scene") : std::prev(it)->second;
  };
  auto where = [&](std::size_t k) {
    return std::string(out.kind[k] == std::uint8_t(ParticleKind::kFluid) ? "fluid" : "wall") + " particle of " + part(k) +
           " at (" + std::to_string(out.pos[k][0]) + ", " + std::to_string(out.pos[k][1]) + ")";
  };
  for_each_close_pair(
      n, ClosePairsGrid{dims, 0.5 * dp}, [&](std::size_t k) { return out.pos[k]; },
      [&](std::size_t i, std::size_t j, double) {
        const std::size_t later = std::max(i, j), earlier = std::min(i, j);
        throw std::invalid_argument(part(later) + ": overlaps " + part(earlier) + ": a " + where(earlier) + " and a " +
                                    where(later) + " are closer than dp/2 (move or trim the blocks)");
      });
}

// The buffers of an open-boundary duct (physics/open_boundary.hpp), made from the fluid the
// blocks put between the planes: the inlet buffer repeats the lattice of the first L of the duct
// upstream of x_in, with each band's phase and velocity; the outlet buffer repeats the last L
// downstream of x_out, as it is. `add` appends one particle. Returns, per phase, the spare
// parked particles to add (added last, after the walls: they share one spot and sit outside the
// overlap check) and that spot.
struct Spares {
  std::vector<std::size_t> count;
  std::vector<Vec3d> spot;
};

template <class Add>
Spares add_open_boundary_buffers(const SimulationConfig& cfg, double h, const std::vector<double>& rho0, Add&& add,
                               InitialParticles& out) {
  const OpenBoundaryConfig& ob = cfg.open_boundary;
  const OpenBoundaryPlanes pl = open_boundary_planes(cfg, h);
  const int dims = cfg.dims;
  const double eps = 1e-9 * cfg.dp;
  const bool two = cfg.two_phase();
  const std::size_t n_fluid = out.size();
  for (std::size_t i = 0; i < n_fluid; ++i) {
    const double x = out.pos[i][0];
    if (x < pl.inlet_x - eps || x > pl.outlet_x + eps)
      throw std::invalid_argument("fluid_blocks: a fluid particle at x = " + std::to_string(x) +
                                  " m lies outside the duct between open_boundaries.inlet_x (" +
                                  std::to_string(pl.inlet_x) + ") and outlet_x (" + std::to_string(pl.outlet_x) +
                                  "): the buffers beyond the planes are made by the solver");
  }
  // Across the band (along the vertical axis v): the shape of its profile at height y, before
  // scaling. A wall-layer band's edge meets a wall unless another band shares it.
  const std::size_t v = std::size_t(dims - 1);
  auto shared_edge = [&](const InletBand& b, double y) {
    for (const auto& o : ob.inlet)
      if (&o != &b && (std::abs(o.section.min[v] - y) < eps || std::abs(o.section.max[v] - y) < eps)) return true;
    return false;
  };
  auto profile_shape = [&](const InletBand& b, double y) {
    const double lo = b.section.min[v], hi = b.section.max[v], s = (y - lo) / (hi - lo);
    if (b.profile == InletProfile::kUniform) return 1.0;
    const bool wall_lo = b.profile == InletProfile::kLaminar || !shared_edge(b, lo);
    const bool wall_hi = b.profile == InletProfile::kLaminar || !shared_edge(b, hi);
    if (wall_lo && wall_hi) return s * (1 - s);
    if (wall_lo) return 1 - (1 - s) * (1 - s);
    if (wall_hi) return 1 - s * s;
    return 1.0;
  };
  auto band_of = [&](const Vec3d& p) -> const InletBand* {
    for (const auto& b : ob.inlet) {
      bool in = true;
      for (int d = 1; d < dims; ++d) in = in && p[d] >= b.section.min[d] - eps && p[d] <= b.section.max[d] + eps;
      if (in) return &b;
    }
    return nullptr;
  };
  const auto fluid_kind = std::uint8_t(ParticleKind::kFluid);
  std::vector<std::size_t> inlet_count(rho0.size(), 0), duct_count(rho0.size(), 0);
  std::vector<std::vector<std::size_t>> band_points(ob.inlet.size());
  std::vector<Vec3d> inlet_spot(rho0.size());
  for (std::size_t i = 0; i < n_fluid; ++i) {
    const Vec3d p = out.pos[i];
    const int phase = two ? out.phase[i] : 0;
    ++duct_count[std::size_t(phase)];
    if (!ob.inlet.empty() && p[0] < pl.inlet_x + pl.length - eps) {
      const InletBand* b = band_of(p);
      if (!b)
        throw std::invalid_argument("open_boundaries.inlet: no band covers the inlet section at (y, z) = (" +
                                    std::to_string(p[1]) + ", " + std::to_string(p[2]) + ") m, where the duct holds fluid");
      const double rho = b->phase == phase ? out.rho[i] : rho0[std::size_t(b->phase)];
      const Vec3d q{p[0] - pl.length, p[1], p[2]};
      // The band's shape here; scaled to the band's mean below, once all its points are in.
      const double shape = profile_shape(*b, p[std::size_t(dims - 1)]);
      add(q, Vec3d{b->velocity * shape, 0, 0}, rho, fluid_kind, 0, b->phase, Zone::kInlet);
      band_points[std::size_t(b - ob.inlet.data())].push_back(out.size() - 1);
      if (inlet_count[std::size_t(b->phase)]++ == 0) inlet_spot[std::size_t(b->phase)] = q;
    }
    if (p[0] >= pl.outlet_x - pl.length - eps) {
      add(Vec3d{p[0] + pl.length, p[1], p[2]}, out.vel[i], out.rho[i], fluid_kind, 0, phase, Zone::kOutlet);
    }
  }
  // A shaped band's velocities scaled so that their lattice mean is the band's velocity: the
  // inlet then feeds exactly ρ·velocity·height.
  for (std::size_t k = 0; k < ob.inlet.size(); ++k) {
    if (ob.inlet[k].profile == InletProfile::kUniform || band_points[k].empty()) continue;
    double sum = 0;
    for (std::size_t j : band_points[k]) sum += out.vel[j][0];
    const double scale = ob.inlet[k].velocity * double(band_points[k].size()) / sum;
    for (std::size_t j : band_points[k]) out.vel[j][0] *= scale;
  }
  // An outlet alone (no bands) feeds nothing: its parked slots are never claimed, so none are kept.
  Spares sp{std::vector<std::size_t>(rho0.size()), inlet_spot};
  if (!ob.inlet.empty())
    for (std::size_t k = 0; k < rho0.size(); ++k)
      sp.count[k] = inlet_count[k] + std::size_t(std::ceil(ob.spares * double(duct_count[k])));
  return sp;
}

// A tank's box with its walls: the inner box grown by the wall layers on each side that has one.
Box container_outer(const Container& c, int dims, double h, double dp) {
  const int layers = c.layers > 0 ? c.layers : default_wall_layers(h, dp);
  Box outer = c.inner;
  for (int d = 0; d < dims; ++d) {
    if (c.sides[2 * d]) outer.min[d] -= layers * dp;
    if (c.sides[2 * d + 1]) outer.max[d] += layers * dp;
  }
  return outer;
}

}  // namespace

Vec3d Rotation::apply_vector(const Vec3d& v) const {
  const double a = angle_deg * 3.14159265358979323846 / 180, c = std::cos(a), s = std::sin(a);
  return {c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]};
}

bool kept_by_cuts(const std::vector<Cut>& cuts, const Vec3d& p, double dp) {
  for (const auto& c : cuts) {
    double s = 0;
    for (int d = 0; d < 3; ++d) s += (p[d] - c.point[d]) * c.normal[d];
    if (s < kCutMargin * dp) return false;
  }
  return true;
}

Vec3d Rotation::apply(const Vec3d& p) const {
  const Vec3d r = apply_vector({p[0] - pivot[0], p[1] - pivot[1], 0});
  return {pivot[0] + r[0], pivot[1] + r[1], p[2]};
}

InitialParticles build_scene(const SimulationConfig& cfg, double h, double c0) {
  return build_scene(cfg, h, std::vector<double>{c0});
}

InitialParticles build_scene(const SimulationConfig& cfg, double h, const std::vector<double>& c0) {
  InitialParticles out;
  const int dims = cfg.dims;
  const double dp = cfg.dp;
  const bool two = cfg.two_phase();
  if (two && c0.size() != cfg.phases.size())
    throw std::invalid_argument("build_scene: one sound speed per phase is needed");
  // The EOS of each phase (one fluid: the case's), and the walls' (two phases: boundary_phase's).
  std::vector<TaitEos> eos;
  std::vector<double> rho0;
  if (two) {
    for (std::size_t k = 0; k < cfg.phases.size(); ++k) {
      eos.emplace_back(float(cfg.phases[k].rho0), float(c0[k]), float(cfg.phases[k].gamma));
      rho0.push_back(cfg.phases[k].rho0);
    }
  } else {
    eos.emplace_back(float(cfg.rho0), float(c0.at(0)), float(cfg.gamma));
    rho0.push_back(cfg.rho0);
  }
  const int wall_phase = two ? cfg.multiphase.boundary_phase : 0;
  for (std::size_t i = 0; i < cfg.fluid.size(); ++i)
    if (cfg.fluid[i].phase < 0 || std::size_t(cfg.fluid[i].phase) >= eos.size())
      throw std::invalid_argument("fluid_blocks[" + std::to_string(i) + "].phase: no such phase");
  const auto fluid_kind = std::uint8_t(ParticleKind::kFluid);
  const auto wall_kind = std::uint8_t(ParticleKind::kBoundary);
  Vec3d g = cfg.gravity;
  for (int d = 0; d < 3; ++d)
    if (cfg.periodic[d]) g[d] = 0;

  const bool open = cfg.open_boundary.enabled;
  auto add = [&](const Vec3d& p, const Vec3d& v, double rho, std::uint8_t kind,
                 std::uint16_t body, int phase, Zone zone = Zone::kFluid) {
    out.pos.push_back(p);
    out.vel.push_back(v);
    out.rho.push_back(float(rho));
    out.kind.push_back(kind);
    out.body.push_back(body);
    if (two) out.phase.push_back(std::uint8_t(phase));
    if (open) out.zone.push_back(std::uint8_t(zone));
  };
  // Hydrostatic pressure at p: the weight of the fluid above it, block by block, so stacked
  // layers (oil over water) start in balance. `margin`: how far across gravity a column reaches.
  auto column_pressure = [&](const Vec3d& p, double margin) {
    double pr = 0;
    for (const auto& f : cfg.fluid)
      if (f.hydrostatic && under_column(f, p, g, dims, margin))
        pr += weight_above(f, p, g, rho0[std::size_t(f.phase)], dims);
    return pr;
  };
  // Density of a boundary particle: the hydrostatic value of the deepest column reaching within
  // 2h of it across gravity, taken at the block's nearest point q and continued to the particle
  // with that block's density (dP/dx = ρ g), so walls under standing water start in balance with
  // it; ρ0 elsewhere.
  auto wall_density = [&](const Vec3d& p) {
    double pr = 0;
    for (const auto& f : cfg.fluid) {
      if (!f.hydrostatic || !under_column(f, p, g, dims, 2 * h)) continue;
      Vec3d q = p;
      double extra = 0;
      for (int d = 0; d < dims; ++d) {
        q[d] = std::clamp(p[d], f.box.min[d], f.box.max[d]);
        extra += rho0[std::size_t(f.phase)] * g[d] * (p[d] - q[d]);
      }
      pr = std::max(pr, column_pressure(q, 1e-9 * dp) + extra);
    }
    return double(eos[std::size_t(wall_phase)].density(float(pr)));
  };

  bool turned = false;
  std::vector<ScenePart> parts;  // for the overlap check's words
  for (const auto& f : cfg.fluid) {
    parts.emplace_back(out.size(), "fluid_blocks[" + std::to_string(&f - cfg.fluid.data()) + "]");
    turned = turned || f.rotation.active() || !f.cuts.empty();
    for_each_lattice_point(f.box, dims, dp, [&](const Vec3d& local) {
      const Vec3d p = f.rotation.active() ? f.rotation.apply(local) : local;
      if (!kept_by_cuts(f.cuts, p, dp)) return;
      if (f.rotation.active()) {
        add(p, f.velocity, rho0[std::size_t(f.phase)], fluid_kind, 0, f.phase);
        return;
      }
      if (f.sphere.radius > 0 && f.sphere.contains(p, dims) == f.outside_sphere) return;
      if (f.wave.wavelength > 0) {
        const double y = f.wave.level + f.wave.amplitude * std::cos(2 * 3.14159265358979323846 * p[0] / f.wave.wavelength);
        if ((p[dims - 1] < y) == f.above_wave) return;
      }
      const double pr = f.hydrostatic ? column_pressure(p, 1e-9 * dp) : 0;
      add(p, f.velocity, eos[std::size_t(f.phase)].density(float(pr)), fluid_kind, 0, f.phase);
    });
  }
  Spares spares;
  parts.emplace_back(out.size(), "open_boundaries");
  if (open) spares = add_open_boundary_buffers(cfg, h, rho0, add, out);
  for (const auto& w : cfg.walls) {
    parts.emplace_back(out.size(), "walls[" + std::to_string(&w - cfg.walls.data()) + "]");
    std::uint16_t body = 0;
    if (w.moving) {
      out.motions.push_back(w.motion);
      body = std::uint16_t(out.motions.size());
    }
    const Vec3d v0 = (w.moving && w.motion.start_time <= 0) ? w.motion.velocity : Vec3d{0, 0, 0};
    turned = turned || w.rotation.active() || !w.cuts.empty();
    for_each_lattice_point(w.box, dims, dp, [&](const Vec3d& local) {
      const Vec3d p = w.rotation.active() ? w.rotation.apply(local) : local;
      if (!kept_by_cuts(w.cuts, p, dp)) return;
      add(p, v0, wall_density(p), wall_kind, body, wall_phase);
    });
  }
  for (const auto& c : cfg.containers) {
    parts.emplace_back(out.size(), "containers[" + std::to_string(&c - cfg.containers.data()) + "]");
    const Box outer = container_outer(c, dims, h, dp);
    // Lattice aligned with the inner box, so fluid filling it continues the same lattice.
    for_each_lattice_point(outer, dims, dp, [&](const Vec3d& p) {
      if (inside(c.inner, p, dims)) return;
      add(p, {0, 0, 0}, wall_density(p), wall_kind, 0, wall_phase);
    });
  }
  if (turned || open) check_no_overlap(out, out.size(), dims, dp, parts);
  for (std::size_t k = 0; k < spares.count.size(); ++k)
    for (std::size_t s = 0; s < spares.count[k]; ++s)
      add(spares.spot[k], Vec3d{0, 0, 0}, rho0[k], fluid_kind, 0, int(k), Zone::kParked);
  if (out.size() == 0) throw std::invalid_argument("the scene has no particles");
  if (out.count(fluid_kind) == 0) throw std::invalid_argument("the scene has no fluid particles");
  if (out.size() > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("the scene has more than 2^32 particles");
  return out;
}

namespace {

// Lattice points of a box (for_each_lattice_point's count), as a double.
double lattice_count(const Box& b, int dims, double dp) {
  double n = 1;
  for (int d = 0; d < dims; ++d) {
    const double len = b.max[d] - b.min[d];
    n *= len > 0 ? std::floor(len / dp + 1e-6) : 0.0;
  }
  return n;
}

}  // namespace

SceneScale estimate_scale(const SimulationConfig& cfg, double h) {
  const int dims = cfg.dims;
  const double dp = cfg.dp;
  SceneScale s;
  Box extent;
  bool any = false;
  auto grow = [&](const Box& b) {
    for (int d = 0; d < dims; ++d) {
      extent.min[d] = any ? std::min(extent.min[d], b.min[d]) : b.min[d];
      extent.max[d] = any ? std::max(extent.max[d], b.max[d]) : b.max[d];
    }
    any = true;
  };
  double fluid = 0;
  for (const auto& f : cfg.fluid) {
    fluid += lattice_count(f.box, dims, dp);
    grow(f.box);
  }
  // The inlet and outlet buffers each repeat at most the whole duct; the spares a fraction of it.
  if (cfg.open_boundary.enabled) fluid *= 3 + std::max(0.0, cfg.open_boundary.spares);
  double walls = 0;
  for (const auto& w : cfg.walls) {
    walls += lattice_count(w.box, dims, dp);
    grow(w.box);
  }
  for (const auto& c : cfg.containers) {
    const Box outer = container_outer(c, dims, h, dp);
    // The shell: the outer lattice less the inner one, plus a layer of slack for rounding.
    walls += std::max(0.0, lattice_count(outer, dims, dp) - lattice_count(c.inner, dims, dp));
    double face = 0;
    for (int d = 0; d < dims; ++d) {
      Box f = outer;
      f.max[d] = f.min[d] + dp;
      face += 2 * lattice_count(f, dims, dp);
    }
    walls += face;
    grow(outer);
  }
  s.particles = fluid + walls;
  // Cells of side 2h over the domain; with no domain set, the scene's extent widened by half its
  // size on each side (run.cpp's default).
  Box dom = cfg.domain;
  bool dom_set = false;
  for (int d = 0; d < dims; ++d) dom_set = dom_set || dom.max[d] > dom.min[d];
  if (!dom_set && any) {
    dom = extent;
    for (int d = 0; d < dims; ++d) {
      const double ext = extent.max[d] - extent.min[d];
      dom.min[d] -= 0.5 * ext;
      dom.max[d] += 0.5 * ext;
    }
  }
  s.cells = 1;
  for (int d = 0; d < dims; ++d) s.cells *= std::floor(std::max(0.0, dom.max[d] - dom.min[d]) / (2 * h)) + 1;
  return s;
}

Box bounding_box(const InitialParticles& p, int dims) {
  Box b;
  for (int d = 0; d < 3; ++d) {
    b.min[d] = std::numeric_limits<double>::infinity();
    b.max[d] = -std::numeric_limits<double>::infinity();
  }
  for (const auto& x : p.pos)
    for (int d = 0; d < dims; ++d) {
      b.min[d] = std::min(b.min[d], x[d]);
      b.max[d] = std::max(b.max[d], x[d]);
    }
  for (int d = dims; d < 3; ++d) b.min[d] = b.max[d] = 0;
  return b;
}

}  // namespace sph
