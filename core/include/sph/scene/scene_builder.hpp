#pragma once
// Geometry → particles: fluid blocks, wall blocks (plates, pistons) and tanks on the dp lattice.
// Dimension-independent (2D scenes ignore z). The engine copies the result into its own store.
#include <array>
#include <cstdint>
#include <vector>

#include "sph/engine/config.hpp"
#include "sph/physics/open_boundary.hpp"

namespace sph {

struct InitialParticles {
  std::vector<Vec3d> pos;             // m
  std::vector<Vec3d> vel;             // m/s
  std::vector<float> rho;             // kg/m³
  std::vector<std::uint8_t> kind;     // ParticleKind
  std::vector<std::uint16_t> body;    // 0 fixed; k ≥ 1: motions[k-1]
  std::vector<std::uint8_t> phase;    // two-phase scenes: fluid phase (walls: the boundary phase)
  std::vector<std::uint8_t> zone;     // open-boundary scenes: Zone (walls: kFluid); else empty
  std::vector<Motion> motions;

  std::size_t size() const { return pos.size(); }
  std::size_t count(std::uint8_t k) const;
};

// Builds the particles of a case. `c0` is the resolved reference sound speed (m/s), used for the
// hydrostatic initial densities. Throws std::invalid_argument naming what is wrong.
InitialParticles build_scene(const SimulationConfig& cfg, double h, double c0);
// Two phases: c0 of each phase (scene_sound_speeds in run.hpp); one entry for one fluid.
InitialParticles build_scene(const SimulationConfig& cfg, double h, const std::vector<double>& c0);

// The buffer planes of a case with open boundaries (L = layers·dp, layers ≥ 1).
OpenBoundaryPlanes open_boundary_planes(const SimulationConfig& cfg, double h);

// Boundary layers a wall needs so that a fluid particle at the wall sees a full support.
int default_wall_layers(double h, double dp);

// The box the particles of the scene occupy (first `dims` axes meaningful).
Box bounding_box(const InitialParticles& p, int dims);

}  // namespace sph
