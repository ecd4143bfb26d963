// Validation of a CaseSpec (its translation to the engine's configuration is to_config.cpp). Each field's own
// range is declared on it in proto/sph/v1/case.proto and checked by check_field_rules; what is
// here are the rules across fields (a box's max above its min, a fluid block inside its walls, a
// reference the scene can serve) and the defaults the declarations give (sph/model/case_defaults.hpp).
#include <algorithm>
#include <cmath>
#include <map>
#include <regex>

#include <google/protobuf/descriptor.h>

#include "field_rules.hpp"
#include "sph/model/case_defaults.hpp"
#include "sph/physics/kernels.hpp"
#include "sph/scene/scene_builder.hpp"
#include "sph/caselib/case_file.hpp"
#include "expressions.hpp"
#include "written_or_default.hpp"

namespace sph::caselib {
namespace {

class Checker {
 public:
  std::vector<FieldError> errors;

  void fail(const std::string& path, const std::string& value, const std::string& why) {
    errors.push_back({path, value, why});
  }
  void finite(const std::string& path, double v) {
    if (!std::isfinite(v)) fail(path, value_text(v), "must be a finite number");
  }
  void vec(const std::string& path, const v1::Vec3& v, int dims) {
    finite(path + ".x", v.x());
    finite(path + ".y", v.y());
    finite(path + ".z", v.z());
    if (dims == 2 && v.z() != 0) fail(path + ".z", value_text(v.z()), "must be 0 in a 2D case");
  }
  void rotation(const std::string& path, const v1::Rotation& r, int dims) { vec(path + ".pivot", r.pivot(), dims); }
  void cuts(const std::string& path, const google::protobuf::RepeatedPtrField<v1::Cut>& cs, int dims) {
    for (int i = 0; i < cs.size(); ++i) {
      const std::string p = path + "[" + std::to_string(i) + "]";
      vec(p + ".point", cs[i].point(), dims);
      vec(p + ".normal", cs[i].normal(), dims);
      const auto& n = cs[i].normal();
      if (!(n.x() * n.x() + n.y() * n.y() + n.z() * n.z() > 0))
        fail(p + ".normal", "(0, 0, 0)", "must be non-zero: it says which side of the plane is kept");
    }
  }
  void box(const std::string& path, bool present, const v1::Box& b, int dims, double dp) {
    if (!present) return fail(path, "", "required");
    vec(path + ".min", b.min(), dims);
    vec(path + ".max", b.max(), dims);
    const char* ax[3] = {"x", "y", "z"};
    const double lo[3] = {b.min().x(), b.min().y(), b.min().z()};
    const double hi[3] = {b.max().x(), b.max().y(), b.max().z()};
    for (int d = 0; d < dims; ++d) {
      if (!(hi[d] > lo[d])) {
        fail(path + ".max." + ax[d], value_text(hi[d]), "must exceed min." + std::string(ax[d]) + " = " + value_text(lo[d]));
      } else if (dp > 0 && (hi[d] - lo[d]) < dp * (1 - 1e-6)) {
        fail(path + ".max." + ax[d], value_text(hi[d]),
             "the box is thinner than one particle_spacing (" + value_text(dp) + " m) along " + ax[d]);
      }
    }
  }
};

constexpr int kMaxListItems = 1000;
constexpr std::size_t kMaxStringBytes = 256;

// Every number of the case, whatever it means, must be finite (NaN slips through comparisons
// like `v > 0` and would reach the engine silently), every enum one the proto names, every list
// and string bounded. Walked by reflection so that a field added to the proto is covered
// without a line here.

void non_finite_numbers(const google::protobuf::Message& m, const std::string& prefix, Checker& k) {
  using google::protobuf::FieldDescriptor;
  const auto* refl = m.GetReflection();
  std::vector<const FieldDescriptor*> fields;
  refl->ListFields(m, &fields);
  for (const FieldDescriptor* f : fields) {
    const std::string path = prefix.empty() ? f->name() : prefix + "." + f->name();
    const auto item = [&](int i) { return path + "[" + std::to_string(i) + "]"; };
    // Every list is bounded: the pairwise overlap checks and the scene builder cost grows with
    // the number of blocks (20,000 blocks took 23 s to build, and cancel could not stop it).
    if (f->is_repeated() && refl->FieldSize(m, f) > kMaxListItems) {
      k.fail(path, std::to_string(refl->FieldSize(m, f)) + " items", "at most " + std::to_string(kMaxListItems));
      continue;
    }
    switch (f->cpp_type()) {
      case FieldDescriptor::CPPTYPE_STRING:
        if (!f->is_repeated() && refl->GetString(m, f).size() > kMaxStringBytes)
          k.fail(path, refl->GetString(m, f), "at most " + std::to_string(kMaxStringBytes) + " bytes");
        break;
      case FieldDescriptor::CPPTYPE_DOUBLE:
      case FieldDescriptor::CPPTYPE_FLOAT:
        if (f->is_repeated()) {
          for (int i = 0; i < refl->FieldSize(m, f); ++i) {
            const double v = f->cpp_type() == FieldDescriptor::CPPTYPE_DOUBLE ? refl->GetRepeatedDouble(m, f, i)
                                                                              : refl->GetRepeatedFloat(m, f, i);
            if (!std::isfinite(v)) k.fail(item(i), value_text(v), "must be a finite number");
          }
        } else {
          const double v = f->cpp_type() == FieldDescriptor::CPPTYPE_DOUBLE ? refl->GetDouble(m, f) : refl->GetFloat(m, f);
          if (!std::isfinite(v)) k.fail(path, value_text(v), "must be a finite number");
        }
        break;
      case FieldDescriptor::CPPTYPE_ENUM: {
        // proto3 keeps numbers it does not know; the engine would read them as some default.
        const int n = f->is_repeated() ? refl->FieldSize(m, f) : 1;
        for (int i = 0; i < n; ++i) {
          const int v = f->is_repeated() ? refl->GetRepeatedEnumValue(m, f, i) : refl->GetEnumValue(m, f);
          if (f->enum_type()->FindValueByNumber(v) == nullptr) {
            std::string names;
            for (int e = 0; e < f->enum_type()->value_count(); ++e)
              names += (e ? ", " : "") + f->enum_type()->value(e)->name();
            k.fail(f->is_repeated() ? item(i) : path, std::to_string(v), "is not one of " + names);
          }
        }
        break;
      }
      case FieldDescriptor::CPPTYPE_MESSAGE:
        if (f->is_repeated()) {
          for (int i = 0; i < refl->FieldSize(m, f); ++i) non_finite_numbers(refl->GetRepeatedMessage(m, f, i), item(i), k);
        } else {
          non_finite_numbers(refl->GetMessage(m, f), path, k);
        }
        break;
      default: break;
    }
  }
}

// What the rules of every part read of the case: its dimension (3 when the case's own is bad, so
// boxes are still checked), its spacing (0 when bad) and whether it has two phases.
struct Scene {
  const v1::CaseSpec& c;
  int dims, ndim;
  double dp, dpv;
  bool two;
};

// One fluid or two, each with a viscosity law and a way to its sound speed.
// A part's name (fluid_blocks[oil_pipe] in overrides and sweeps): a plain identifier, unique in
// its list; and each parameter's.
template <class List>
void check_part_names(const std::string& list, const List& items, Checker& k) {
  static const std::regex form("[A-Za-z_][A-Za-z0-9_]{0,63}");
  std::map<std::string, int> first;
  for (int i = 0; i < items.size(); ++i) {
    const std::string& n = items[i].name();
    if (n.empty()) continue;
    const std::string p = list + "[" + std::to_string(i) + "].name";
    if (!std::regex_match(n, form)) {
      k.fail(p, n, "a name is letters, digits and '_', starting with a letter or '_' (at most 64)");
      continue;
    }
    const auto [it, fresh] = first.emplace(n, i);
    if (!fresh) k.fail(p, n, "is also the name of " + list + "[" + std::to_string(it->second) + "]: names are unique in a list");
  }
}

void check_names(const Scene& s, Checker& k) {
  check_part_names("fluid_blocks", s.c.fluid_blocks(), k);
  check_part_names("walls", s.c.walls(), k);
  check_part_names("containers", s.c.containers(), k);
  check_part_names("open_boundaries.inlet", s.c.open_boundaries().inlet(), k);
  for (const auto& [name, p] : s.c.parameters()) {
    if (!valid_parameter_name(name))
      k.fail("parameters." + name, "", "a parameter's name is letters, digits and '_', starting with a letter, and not a "
                                       "function's name (sin, sqrt, min, max, ...)");
    else if (v1::CaseSpec::descriptor()->FindFieldByName(name))
      k.fail("parameters." + name, "", "is the name of a field of the case: a sweep could not tell them apart");
  }
}

void check_fluids(const Scene& s, Checker& k) {
  const auto& c = s.c;
  const int dims = s.dims;
  const bool two = s.two;
  const double g = std::hypot(c.gravity().x(), c.gravity().y(), c.gravity().z());  // |g|, no overflow
  auto check_fluid = [&](const std::string& path, const v1::Fluid& f) {
    if (!f.has_viscosity() || f.viscosity().law_case() == v1::Viscosity::LAW_NOT_SET)
      k.fail(path + ".viscosity", "", "required: artificial { alpha }, laminar { kinematic_viscosity } or laminar_sps { kinematic_viscosity }");
    if (!f.has_sound_speed() && g == 0)
      k.fail(path + ".sound_speed", "", "must be set when gravity is 0 (there is no depth to scale it from)");
  };
  if (two) {
    if (c.has_fluid()) k.fail("fluid", "", "give either fluid (one phase) or phases (two), not both");
    if (c.phases_size() != 2)
      k.fail("phases", std::to_string(c.phases_size()) + " entries", "a two-phase case lists exactly two fluids");
    for (int i = 0; i < c.phases_size(); ++i) check_fluid("phases[" + std::to_string(i) + "]", c.phases(i));
    if (c.phases_size() == 2 && c.phases(0).viscosity().law_case() != c.phases(1).viscosity().law_case())
      k.fail("phases[1].viscosity", "", "both phases must use the same viscosity law (artificial or laminar)");
    if (c.density_diffusion().kind() == v1::DENSITY_DIFFUSION_KIND_MOLTENI)
      k.fail("density_diffusion.kind", "DENSITY_DIFFUSION_KIND_MOLTENI",
             "not available with two phases (no hydrostatic correction); use DENSITY_DIFFUSION_KIND_FOURTAKAS");
  } else if (!c.has_fluid()) {
    k.fail("fluid", "", "required: density and viscosity of the fluid (or phases, for two)");
  } else {
    check_fluid("fluid", c.fluid());
    if (c.has_multiphase()) k.fail("multiphase", "", "needs phases (two fluids)");
  }
  // The declared range allows up to 3, a 3D case's ∇·r; a 2D one's is at most 2.
  if (dims == 2 && c.shifting().free_surface_threshold() > 2)
    k.fail("shifting.free_surface_threshold", value_text(c.shifting().free_surface_threshold()), "must be in (0, 2] in a 2D case");
  if (dims == 2 || dims == 3) k.vec("gravity", c.gravity(), dims);
}

// The fluid blocks: their boxes, and the shapes and turns each may take.
void check_blocks(const Scene& s, Checker& k) {
  const auto& c = s.c;
  const int ndim = s.ndim;
  const double dpv = s.dpv;
  const bool two = s.two;
  if (c.fluid_blocks_size() == 0) k.fail("fluid_blocks", "", "at least one block of fluid is required");
  for (int i = 0; i < c.fluid_blocks_size(); ++i) {
    const std::string p = "fluid_blocks[" + std::to_string(i) + "]";
    k.box(p + ".box", c.fluid_blocks(i).has_box(), c.fluid_blocks(i).box(), ndim, dpv);
    k.vec(p + ".velocity", c.fluid_blocks(i).velocity(), ndim);
    if (c.fluid_blocks(i).has_sphere()) {
      const v1::Sphere& sp = c.fluid_blocks(i).sphere();
      k.vec(p + ".sphere.center", sp.center(), ndim);
      if (sp.has_stretch()) {
        k.vec(p + ".sphere.stretch", sp.stretch(), ndim);
        const double st[3] = {sp.stretch().x(), sp.stretch().y(), sp.stretch().z()};
        const char* ax[3] = {"x", "y", "z"};
        for (int d = 0; d < ndim; ++d)
          if (!(st[d] > 0))
            k.fail(p + ".sphere.stretch." + ax[d], value_text(st[d]), "must be > 0: the semi-axis is radius × stretch");
      }
    } else if (c.fluid_blocks(i).outside_sphere()) {
      k.fail(p + ".outside_sphere", "true", "needs a sphere");
    }
    if (!c.fluid_blocks(i).has_wave() && c.fluid_blocks(i).above_wave()) {
      k.fail(p + ".above_wave", "true", "needs a wave");
    }
    if (c.fluid_blocks(i).has_rotation()) {
      k.rotation(p + ".rotation", c.fluid_blocks(i).rotation(), ndim);
      if (c.fluid_blocks(i).has_sphere() || c.fluid_blocks(i).has_wave())
        k.fail(p + ".rotation", "", "a turned block takes no sphere or wave (place those in an unturned block)");
    }
    k.cuts(p + ".cuts", c.fluid_blocks(i).cuts(), ndim);
    if (!c.fluid_blocks(i).cuts().empty() && (c.fluid_blocks(i).has_sphere() || c.fluid_blocks(i).has_wave()))
      k.fail(p + ".cuts", "", "a cut block takes no sphere or wave (place those in an uncut block)");
    const int ph = c.fluid_blocks(i).phase();
    if (!two && ph == 1) k.fail(p + ".phase", "1", "a one-fluid case has phase 0 only (list phases for two)");
  }
}

// Walls and containers.
void check_walls(const Scene& s, Checker& k) {
  const auto& c = s.c;
  const int dims = s.dims, ndim = s.ndim;
  const double dpv = s.dpv;
  for (int i = 0; i < c.walls_size(); ++i) {
    const std::string p = "walls[" + std::to_string(i) + "]";
    const auto& w = c.walls(i);
    k.box(p + ".box", w.has_box(), w.box(), ndim, dpv);
    if (w.has_rotation()) k.rotation(p + ".rotation", w.rotation(), ndim);
    k.cuts(p + ".cuts", w.cuts(), ndim);
    if (w.has_motion()) {
      k.vec(p + ".motion.velocity", w.motion().velocity(), ndim);
      if (w.motion().has_stop_time() && w.motion().stop_time() <= w.motion().start_time())
        k.fail(p + ".motion.stop_time", value_text(w.motion().stop_time()), "must exceed start_time (or be left out: never)");
    }
  }
  for (int i = 0; i < c.containers_size(); ++i) {
    const std::string p = "containers[" + std::to_string(i) + "]";
    const auto& t = c.containers(i);
    k.box(p + ".inner", t.has_inner(), t.inner(), ndim, dpv);
    if (t.walls_size() == 0) k.fail(p + ".walls", "", "list at least one side (SIDE_X_MIN, SIDE_X_MAX, SIDE_Y_MIN, ...)");
    for (int j = 0; j < t.walls_size(); ++j) {
      const int s = t.walls(j);
      if (s == v1::SIDE_UNSPECIFIED) k.fail(p + ".walls[" + std::to_string(j) + "]", "SIDE_UNSPECIFIED", "name a side");
      if (dims == 2 && (s == v1::SIDE_Z_MIN || s == v1::SIDE_Z_MAX))
        k.fail(p + ".walls[" + std::to_string(j) + "]", v1::Side_Name(v1::Side(s)), "a 2D case has no z sides");
    }
  }
}

// Fluid on fluid, or in a wall: overlapping particles blow up at the first step.
void check_overlaps(const Scene& s, Checker& k) {
  const auto& c = s.c;
  const int ndim = s.ndim;
  const double dpv = s.dpv;
  // Fluid inside a wall would start with overlapping particles and blow up at the first step.
  auto overlap = [&](const v1::Box& a, const v1::Box& b) {
    const double alo[3] = {a.min().x(), a.min().y(), a.min().z()}, ahi[3] = {a.max().x(), a.max().y(), a.max().z()};
    const double blo[3] = {b.min().x(), b.min().y(), b.min().z()}, bhi[3] = {b.max().x(), b.max().y(), b.max().z()};
    const double tol = 1e-9 * std::max(1.0, dpv);
    for (int d = 0; d < ndim; ++d)
      if (!(alo[d] < bhi[d] - tol && blo[d] < ahi[d] - tol)) return false;
    return true;
  };
  // Turned or cut blocks are not their boxes: the scene builder checks their particles instead.
  auto not_its_box = [](const auto& block) { return block.has_rotation() || !block.cuts().empty(); };
  for (int i = 0; i < c.fluid_blocks_size(); ++i) {
    const auto& fb = c.fluid_blocks(i).box();
    const std::string p = "fluid_blocks[" + std::to_string(i) + "].box";
    for (int j = 0; j < i; ++j)
      if (!c.fluid_blocks(i).has_sphere() && !c.fluid_blocks(j).has_sphere() && !c.fluid_blocks(i).has_wave() &&
          !c.fluid_blocks(j).has_wave() && !not_its_box(c.fluid_blocks(i)) && !not_its_box(c.fluid_blocks(j)) &&
          overlap(fb, c.fluid_blocks(j).box()))
        k.fail(p, "", "overlaps fluid_blocks[" + std::to_string(j) + "].box: particles would sit on each other");
    if (not_its_box(c.fluid_blocks(i))) continue;
    for (int j = 0; j < c.walls_size(); ++j)
      if (!not_its_box(c.walls(j)) && overlap(fb, c.walls(j).box()))
        k.fail(p, "", "overlaps walls[" + std::to_string(j) + "].box: fluid and wall particles would sit on each other");
    for (int j = 0; j < c.containers_size(); ++j) {
      const auto& in = c.containers(j).inner();
      const double flo[3] = {fb.min().x(), fb.min().y(), fb.min().z()}, fhi[3] = {fb.max().x(), fb.max().y(), fb.max().z()};
      const double ilo[3] = {in.min().x(), in.min().y(), in.min().z()}, ihi[3] = {in.max().x(), in.max().y(), in.max().z()};
      const char* ax[3] = {"x", "y", "z"};
      if (!overlap(fb, in)) continue;
      for (int side : c.containers(j).walls()) {
        if (side < v1::SIDE_X_MIN || side > v1::SIDE_Z_MAX) continue;
        const int d = (side - 1) / 2;
        if (d >= ndim) continue;
        const bool low = (side - 1) % 2 == 0;
        const double tol = 1e-9 * std::max(1.0, dpv);
        if (low ? flo[d] < ilo[d] - tol : fhi[d] > ihi[d] + tol)
          k.fail(p + (low ? ".min." : ".max.") + ax[d], value_text(low ? flo[d] : fhi[d]),
                 "reaches into the wall of containers[" + std::to_string(j) + "] (" + v1::Side_Name(v1::Side(side)) +
                     " at " + value_text(low ? ilo[d] : ihi[d]) + " m)");
      }
    }
  }
}

// The domain and its periodic axes.
void check_domain(const Scene& s, Checker& k) {
  const auto& c = s.c;
  const int dims = s.dims, ndim = s.ndim;
  const double dp = s.dp, dpv = s.dpv;
  const auto& dom = c.domain();
  const bool any_periodic = dom.periodic_x() || dom.periodic_y() || dom.periodic_z();
  if (c.has_domain() && dom.has_box()) k.box("domain.box", true, dom.box(), ndim, dpv);
  if (any_periodic && !dom.has_box()) k.fail("domain.box", "", "required with a periodic axis: it defines the period");
  if (dims == 2 && dom.periodic_z()) k.fail("domain.periodic_z", "true", "a 2D case has no z axis");
  if (any_periodic && dom.has_box() && dp > 0) {
    const double lo[3] = {dom.box().min().x(), dom.box().min().y(), dom.box().min().z()};
    const double hi[3] = {dom.box().max().x(), dom.box().max().y(), dom.box().max().z()};
    const bool per[3] = {dom.periodic_x(), dom.periodic_y(), dom.periodic_z()};
    const char* ax[3] = {"x", "y", "z"};
    const double support = 2 * smoothing_length(ndim, dp, coef_h(c));
    for (int d = 0; d < ndim; ++d) {
      if (!per[d]) continue;
      const double L = hi[d] - lo[d];
      const double n = L / dp;
      if (std::abs(n - std::round(n)) > 1e-6 * n)
        k.fail("domain.box.max." + std::string(ax[d]), value_text(hi[d]),
               "a periodic length (" + value_text(L) + " m) must be a whole number of particle_spacing");
      if (L < 3 * support)
        k.fail("domain.box.max." + std::string(ax[d]), value_text(hi[d]),
               "a periodic length must be at least 3 kernel supports (" + value_text(3 * support) + " m)");
    }
  }
}

// The run's times.
void check_time(const Scene& s, Checker& k) {
  const auto& c = s.c;
  if (!c.has_time()) {
    k.fail("time", "", "required: end_time at least");
  } else {
    const auto& t = c.time();
    if (t.output_interval() > 0 && t.end_time() > 0 && t.end_time() / t.output_interval() > 100000)
      k.fail("time.output_interval", value_text(t.output_interval()), "more than 100000 frames: raise the interval");
  }
}

// The flow-regime measures' duct.
void check_flow_regime(const Scene& s, Checker& k) {
  const auto& c = s.c;
  if (c.has_flow_regime()) {
    const auto& fr = c.flow_regime();
    if (!(fr.duct_top() > fr.duct_bottom()))
      k.fail("flow_regime.duct_top", value_text(fr.duct_top()), "must exceed duct_bottom = " + value_text(fr.duct_bottom()));
    if ((fr.x_min() != 0 || fr.x_max() != 0) && !(fr.x_max() > fr.x_min()))
      k.fail("flow_regime.x_max", value_text(fr.x_max()), "must exceed x_min = " + value_text(fr.x_min()));
    if (c.phases_size() < 2) k.fail("flow_regime", "", "measures a two-phase flow: give two `phases`");
  }
}

// The inlet and outlet planes, their bands and the room their buffers need.
void check_open_boundaries(const Scene& s, Checker& k) {
  const auto& c = s.c;
  const int dims = s.dims, ndim = s.ndim;
  const double dp = s.dp;
  const bool two = s.two;
  const auto& dom = c.domain();
  if (c.has_open_boundaries()) {
    const auto& ob = c.open_boundaries();
    const std::string p = "open_boundaries";
    k.finite(p + ".inlet_x", ob.inlet_x());
    if (!(ob.outlet_x() > ob.inlet_x())) k.fail(p + ".outlet_x", value_text(ob.outlet_x()), "must exceed inlet_x = " + value_text(ob.inlet_x()));
    // No bands: an outlet only (fluid reaches it from elsewhere: a junction, reservoirs).
    for (int i = 0; i < ob.inlet_size(); ++i) {
      const auto& b = ob.inlet(i);
      const std::string q = p + ".inlet[" + std::to_string(i) + "]";
      k.finite(q + ".min", b.min());
      if (!(b.max() > b.min())) k.fail(q + ".max", value_text(b.max()), "must exceed min = " + value_text(b.min()));
      if (!two && b.phase() == 1) k.fail(q + ".phase", "1", "a one-fluid case has phase 0 only");
      if (dims == 2 && (b.y_min() != 0 || b.y_max() != 0))
        k.fail(q + ".y_min", value_text(b.y_min()), "a 2D band spans y with min and max; y_min/y_max are for 3D");
      if ((b.y_min() != 0 || b.y_max() != 0) && !(b.y_max() > b.y_min()))
        k.fail(q + ".y_max", value_text(b.y_max()), "must exceed y_min = " + value_text(b.y_min()));
      if (b.fluctuation() > 0 && !(b.fluctuation_period() > 0))
        k.fail(q + ".fluctuation_period", value_text(b.fluctuation_period()),
               "must be > 0 s with fluctuation = " + value_text(b.fluctuation()));
      // The engine fluctuates each phase's inlet as one (physics/inlet_fluctuation.hpp).
      for (int j = 0; j < i; ++j) {
        const auto& a = ob.inlet(j);
        if (a.phase() != b.phase() || (a.fluctuation() == b.fluctuation() && a.fluctuation_period() == b.fluctuation_period()))
          continue;
        k.fail(q + ".fluctuation", value_text(b.fluctuation()) + " (period " + value_text(b.fluctuation_period()) + " s)",
               "must match inlet[" + std::to_string(j) + "] of the same phase: " + value_text(a.fluctuation()) + " (period " +
                   value_text(a.fluctuation_period()) + " s)");
        break;
      }
    }
    if (dom.periodic_x()) k.fail("domain.periodic_x", "true", "open boundaries feed and drain the x axis: it cannot be periodic");
    if (dom.has_box() && dp > 0 && ob.outlet_x() > ob.inlet_x()) {
      const double h = smoothing_length(ndim, dp, coef_h(c));
      const int layers = ob.has_layers() ? ob.layers() : sph::default_wall_layers(h, dp);
      const double L = layers * dp;
      if (ob.inlet_size() > 0 && dom.box().min().x() > ob.inlet_x() - L)
        k.fail("domain.box.min.x", value_text(dom.box().min().x()),
               "must leave room for the inlet buffer: at most inlet_x - " + value_text(L) + " = " + value_text(ob.inlet_x() - L) + " m");
      if (dom.box().max().x() < ob.outlet_x() + L)
        k.fail("domain.box.max.x", value_text(dom.box().max().x()),
               "must leave room for the outlet buffer: at least outlet_x + " + value_text(L) + " = " + value_text(ob.outlet_x() + L) + " m");
    }
  }
}

// A reference needs the scene it compares with.
void check_reference(const Scene& s, Checker& k) {
  const auto& c = s.c;
  const int dims = s.dims;
  const bool two = s.two;
  // References: the scene must fit them.
  const double end = c.time().end_time();
  auto times = [&](const std::string& p, const auto& ts, bool required) {
    if (required && ts.empty()) k.fail(p, "", "list at least one time");
    for (int i = 0; i < ts.size(); ++i)
      if (!(ts[i] > 0 && ts[i] <= end)) k.fail(p + "[" + std::to_string(i) + "]", value_text(ts[i]), "must be in (0, end_time]");
  };
  const auto& r = c.reference();
  const auto& visc0 = two ? c.phases(0).viscosity() : c.fluid().viscosity();
  const bool laminar = visc0.has_laminar() || visc0.has_laminar_sps();
  switch (r.kind_case()) {
    case v1::Reference::kHydrostatic: times("reference.hydrostatic.sample_times", r.hydrostatic().sample_times(), false); break;
    case v1::Reference::kPoiseuille:
      times("reference.poiseuille.sample_times", r.poiseuille().sample_times(), true);
      if (!laminar) k.fail("reference.poiseuille", "", "needs laminar viscosity");
      if (c.gravity().x() == 0) k.fail("gravity.x", "0", "reference.poiseuille needs a body force along x");
      break;
    case v1::Reference::kCouette: {
      times("reference.couette.sample_times", r.couette().sample_times(), true);
      if (!laminar) k.fail("reference.couette", "", "needs laminar viscosity");
      bool moving = false;
      for (const auto& w : c.walls()) moving = moving || w.has_motion();
      if (!moving) k.fail("reference.couette", "", "needs a wall with motion (the sliding plate)");
      break;
    }
    case v1::Reference::kDamBreakFront: {
      const auto& d = r.dam_break_front().data();
      if (d.empty()) k.fail("reference.dam_break_front.data", "", "list at least one {t, x} point");
      for (int i = 0; i < d.size(); ++i)
        if (!(d[i].t() > 0) || !std::isfinite(d[i].t()))
          k.fail("reference.dam_break_front.data[" + std::to_string(i) + "].t", value_text(d[i].t()), "must be > 0");
      break;
    }
    case v1::Reference::kRayleighTaylor: {
      times("reference.rayleigh_taylor.sample_times", r.rayleigh_taylor().sample_times(), true);
      bool wave = false;
      for (const auto& b : c.fluid_blocks()) wave = wave || b.has_wave();
      if (!two || !wave) k.fail("reference.rayleigh_taylor", "", "needs two phases and a fluid block with a wave");
      if (!c.domain().periodic_x()) k.fail("domain.periodic_x", "false", "reference.rayleigh_taylor needs a periodic x axis");
      break;
    }
    case v1::Reference::kDevelopedChannel: {
      const auto& d = r.developed_channel();
      times("reference.developed_channel.sample_times", d.sample_times(), false);
      if (!laminar) k.fail("reference.developed_channel", "", "needs laminar viscosity");
      if (!c.has_open_boundaries() || c.open_boundaries().inlet_size() == 0)
        k.fail("reference.developed_channel", "", "needs open_boundaries with an inlet (at least one band)");
      if (dims != 2) k.fail("reference.developed_channel", "", "is a 2D check");
      if ((d.x_min() != 0 || d.x_max() != 0) && !(d.x_max() > d.x_min()))
        k.fail("reference.developed_channel.x_max", value_text(d.x_max()), "must exceed x_min = " + value_text(d.x_min()));
      break;
    }
    case v1::Reference::kDroplet:
      times("reference.droplet.sample_times", r.droplet().sample_times(), false);
      if (!two || c.multiphase().surface_tension() <= 0)
        k.fail("reference.droplet", "", "needs two phases and multiphase.surface_tension > 0");
      if (dims != 2) k.fail("reference.droplet", "", "is a 2D check (Δp = σ/R)");
      break;
    default: break;
  }
}

}  // namespace

std::vector<FieldError> validate(const v1::CaseSpec& c) {
  Checker k;
  non_finite_numbers(c, "", k);
  if (!k.errors.empty()) return k.errors;  // the rules below assume finite numbers
  check_field_rules(c, "", k.errors);
  // The name becomes file and folder names: it starts with a letter, digit or '_' (never "..").
  if (c.has_name() && !std::regex_match(c.name(), std::regex("[A-Za-z0-9_][A-Za-z0-9_.-]{0,127}")))
    k.fail("name", c.name(), "use 1-128 letters, digits, '_', '-' or '.', starting with a letter, digit or '_'");
  const int dims = c.dimensions();
  const double dp = c.particle_spacing();
  const Scene s{c, dims, (dims == 2 || dims == 3) ? dims : 3, dp, dp > 0 ? dp : 0, c.phases_size() > 0};
  for (auto part : {check_names, check_fluids, check_blocks, check_walls, check_overlaps, check_domain, check_time, check_flow_regime,
                    check_open_boundaries, check_reference})
    part(s, k);
  return k.errors;
}

}  // namespace sph::caselib
