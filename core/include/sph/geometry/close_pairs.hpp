#pragma once
// Every pair of points closer than a radius, on a hash grid of cells of about that size: what the
// scene builder's overlap check and the flow-regime analysis's connected regions both need, on
// host data outside the solver (which has its own cell list over its particle store).
#include <algorithm>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace sph {

struct ClosePairsGrid {
  int dims = 2;
  double radius = 0;
  // > 0: the x axis wraps over [x0, x0 + periodic_length) and x separations take the nearest image.
  double x0 = 0, periodic_length = 0;
};

// Calls visit(i, j, r2) once for each pair i < j of the n points pos(k) (anything indexable by
// 0..2) closer than g.radius.
template <class Pos, class Visit>
void for_each_close_pair(std::size_t n, const ClosePairsGrid& g, Pos&& pos, Visit&& visit) {
  using Cell = std::array<std::int64_t, 3>;
  struct CellHash {
    std::size_t operator()(const Cell& c) const {
      return std::size_t(c[0] * 73856093LL) ^ std::size_t(c[1] * 19349663LL) ^ std::size_t(c[2] * 83492791LL);
    }
  };
  const bool periodic = g.periodic_length > 0;
  const std::int64_t nx = periodic ? std::max<std::int64_t>(1, std::int64_t(g.periodic_length / g.radius)) : 0;
  const double cell_x = periodic ? g.periodic_length / double(nx) : g.radius;
  auto wrap = [&](std::int64_t cx) { return periodic ? ((cx % nx) + nx) % nx : cx; };
  auto cell_of = [&](std::size_t k) {
    const auto p = pos(k);
    Cell c{wrap(std::int64_t(std::floor((p[0] - g.x0) / cell_x))), std::int64_t(std::floor(p[1] / g.radius)), 0};
    if (g.dims == 3) c[2] = std::int64_t(std::floor(p[2] / g.radius));
    return c;
  };
  std::unordered_map<Cell, std::vector<std::size_t>, CellHash> cells;
  for (std::size_t k = 0; k < n; ++k) cells[cell_of(k)].push_back(k);
  const double r2_max = g.radius * g.radius;
  for (std::size_t i = 0; i < n; ++i) {
    const Cell c = cell_of(i);
    const auto pi = pos(i);
    // The distinct x neighbours (a periodic axis of one or two cells would repeat some).
    std::vector<std::int64_t> xs;
    for (int dx = -1; dx <= 1; ++dx) {
      const std::int64_t x = wrap(c[0] + dx);
      bool seen = false;
      for (std::int64_t v : xs) seen = seen || v == x;
      if (!seen) xs.push_back(x);
    }
    for (int dz = g.dims == 3 ? -1 : 0; dz <= (g.dims == 3 ? 1 : 0); ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (std::int64_t x : xs) {
          const auto it = cells.find(Cell{x, c[1] + dy, c[2] + dz});
          if (it == cells.end()) continue;
          for (std::size_t j : it->second) {
            if (j <= i) continue;
            const auto pj = pos(j);
            double dx = pi[0] - pj[0];
            if (periodic) dx -= g.periodic_length * std::round(dx / g.periodic_length);
            const double dy_ = pi[1] - pj[1], dz_ = g.dims == 3 ? pi[2] - pj[2] : 0.0;
            const double r2 = dx * dx + dy_ * dy_ + dz_ * dz_;
            if (r2 < r2_max) visit(i, j, r2);
          }
        }
  }
}

}  // namespace sph
