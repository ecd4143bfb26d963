#pragma once
// The dam-break scenes of the benchmarks, built in code with the parameters docs/performance.md gives.
#include <cmath>

#include "sph/engine/config.hpp"

namespace sph::bench {

inline SimulationConfig dam_break_2d(double dp, double end_time) {
  SimulationConfig c;
  c.name = "dam_break_2d";
  c.dims = 2;
  c.dp = dp;
  c.kernel = KernelType::kWendlandC2;
  c.coefh = 1.0;
  c.rho0 = 1000;
  c.c0 = 20 * std::sqrt(9.81 * 2.0);
  c.viscosity = ViscosityType::kArtificial;
  c.alpha = 0.02;
  c.diffusion = DensityDiffusionType::kFourtakas;
  c.delta = 0.1;
  c.gravity = {0, -9.81, 0};
  FluidBlock f;
  f.box.max = {1.0, 2.0, 0};
  c.fluid.push_back(f);
  Container t;
  t.inner.max = {4.0, 3.0, 0};
  t.sides = {true, true, true, false, false, false};
  t.layers = 1;  // as the DualSPHysics comparison case (21,001 particles)
  c.containers.push_back(t);
  c.domain.min = {-0.1, -0.1, 0};
  c.domain.max = {4.1, 6.0, 0};
  c.integrator = IntegratorType::kVerlet;
  c.verlet_corrector_steps = 40;
  c.cfl = 0.2;
  c.end_time = end_time;
  c.output_interval = 0;
  c.max_density_error = 0.2;
  return c;
}

inline SimulationConfig dam_break_3d(double dp, double end_time) {
  SimulationConfig c;
  c.name = "dam_break_3d_column";
  c.dims = 3;
  c.dp = dp;
  c.kernel = KernelType::kCubicSpline;
  c.coefh = 1.0;
  c.rho0 = 1000;
  c.c0 = 20 * std::sqrt(9.81 * 0.3);
  c.viscosity = ViscosityType::kArtificial;
  c.alpha = 0.1;
  c.diffusion = DensityDiffusionType::kFourtakas;
  c.delta = 0.1;
  c.gravity = {0, 0, -9.81};
  FluidBlock f;
  f.box.max = {0.4, 0.67, 0.3};
  c.fluid.push_back(f);
  Container t;
  t.inner.max = {1.6, 0.67, 0.4};
  t.sides = {true, true, true, true, true, false};
  t.layers = 1;  // as DualSPHysics' example: one layer of boundary particles
  c.containers.push_back(t);
  WallBlock column;
  column.box.min = {0.9, 0.24, 0};
  column.box.max = {0.9 + 0.12, 0.24 + 0.12, 0.45};
  c.walls.push_back(column);
  c.domain.min = {-0.1, -0.1, -0.1};
  c.domain.max = {1.7, 0.77, 1.2};
  c.integrator = IntegratorType::kVerlet;
  c.verlet_corrector_steps = 40;
  c.cfl = 0.2;
  c.end_time = end_time;
  c.output_interval = 0;
  c.max_density_error = 0.2;
  return c;
}

}  // namespace sph::bench
