#pragma once
// Neighbour search by cells (seed §3.1; STYLE.md #7): cells of side ≥ 2h, particles sorted by
// cell, arrays reordered. The sort key is 2·cell + kind, so inside a cell boundary particles come
// before fluid ones: a boundary particle, which interacts with fluid only, visits just the fluid
// part of each cell, and a fluid particle visits a row of three adjacent cells as one contiguous
// index range. Periodic axes wrap the cell index and shift the separation by the period.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "sph/engine/particles.hpp"

namespace sph {

template <int D>
struct CellGrid {
  std::array<double, D> origin{};     // m
  std::array<double, D> cell_size{};  // m, ≥ 2h
  std::array<int, D> n{};             // cells per axis
  std::array<bool, D> periodic{};
  std::array<double, D> period{};     // m (periodic axes)

  // `lo`/`hi`: the domain. Periodic axes use exactly the domain's length, divided into
  // floor(L / 2h) cells; that needs at least three cells, or one neighbour would be seen twice.
  static CellGrid make(const std::array<double, D>& lo, const std::array<double, D>& hi,
                       const std::array<bool, D>& periodic, double support) {
    CellGrid g;
    for (int d = 0; d < D; ++d) {
      const double len = hi[d] - lo[d];
      g.origin[d] = lo[d];
      g.periodic[d] = periodic[d];
      if (periodic[d]) {
        g.n[d] = int(std::floor(len / support));
        if (g.n[d] < 3) {
          throw std::invalid_argument("periodic axis " + std::to_string(d) + " is " +
                                      std::to_string(len) + " m long: it must be at least 3 kernel "
                                      "supports (3·2h = " + std::to_string(3 * support) + " m)");
        }
        g.cell_size[d] = len / g.n[d];
        g.period[d] = len;
      } else {
        g.n[d] = std::max(1, int(std::ceil(len / support)));
        g.cell_size[d] = support;
        g.period[d] = 0;
      }
    }
    return g;
  }

  std::size_t num_cells() const {
    std::size_t c = 1;
    for (int d = 0; d < D; ++d) c *= std::size_t(n[d]);
    return c;
  }

  int coord(int d, double x) const {
    const int c = int(std::floor((x - origin[d]) / cell_size[d]));
    return std::clamp(c, 0, n[d] - 1);
  }

  std::size_t linear(const std::array<int, D>& c) const {
    std::size_t idx = std::size_t(c[D - 1]);
    for (int d = D - 2; d >= 0; --d) idx = idx * std::size_t(n[d]) + std::size_t(c[d]);
    return idx;
  }
};

// The sorted cell index: begin[2c] .. begin[2c+1] boundary particles of cell c,
// begin[2c+1] .. begin[2c+2] fluid particles of cell c.
//
// Pair separations come from cell-relative float offsets: off = x - (origin + c·cell_size), so
// r_ab = off_a - off_b - δ·cell_size for a neighbour in cell c_a + δ. That is exact in float
// whatever the size of the domain (DESIGN.md: a 3 m duct at dp = 5e-4 m), and it holds across a
// periodic wrap too, because a periodic axis is a whole number of cells (n·cell_size = L).
template <int D>
class CellList {
 public:
  CellGrid<D> grid;
  std::vector<std::uint32_t> begin;  // size 2·cells + 1
  std::array<std::vector<float>, D> offset;  // m, cell-relative position of each sorted particle
  std::array<std::vector<std::int32_t>, D> cell;  // cell coordinate of each sorted particle

  // After the store is sorted: offsets and cell coordinates of every particle.
  void compute_offsets(const ParticleStore<D>& s) {
    const std::ptrdiff_t n = std::ptrdiff_t(s.size());
    for (int d = 0; d < D; ++d) {
      offset[d].resize(s.size());
      cell[d].resize(s.size());
    }
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      for (int d = 0; d < D; ++d) {
        const int c = grid.coord(d, s.pos[d][i]);
        cell[d][i] = c;
        offset[d][i] = float(s.pos[d][i] - (grid.origin[d] + c * grid.cell_size[d]));
      }
    }
  }

  // Calls visit(first, last, shift) for each neighbour cell of cell `c` (3^D of them, fewer at a
  // closed edge), with shift[d] = -δ_d · cell_size_d to add to off_a - off_b.
  template <class Visit>
  void for_each_cell(const std::array<int, D>& c, bool fluid_only, Visit&& visit) const {
    const std::uint32_t kind_lo = fluid_only ? 1 : 0;
    std::array<int, D> nb;
    std::array<float, D> shift;
    auto emit = [&]() {
      const std::size_t lin = grid.linear(nb);
      const std::uint32_t b0 = begin[2 * lin + kind_lo], b1 = begin[2 * lin + 2];
      if (b0 < b1) visit(b0, b1, shift);
    };
    auto axis = [&](int d, int delta) {
      int cc = c[d] + delta;
      if (cc < 0 || cc >= grid.n[d]) {
        if (!grid.periodic[d]) return false;
        cc = cc < 0 ? cc + grid.n[d] : cc - grid.n[d];
      }
      nb[d] = cc;
      shift[d] = -float(delta * grid.cell_size[d]);
      return true;
    };
    if constexpr (D == 2) {
      for (int dy = -1; dy <= 1; ++dy) {
        if (!axis(1, dy)) continue;
        for (int dx = -1; dx <= 1; ++dx)
          if (axis(0, dx)) emit();
      }
    } else {
      for (int dz = -1; dz <= 1; ++dz) {
        if (!axis(2, dz)) continue;
        for (int dy = -1; dy <= 1; ++dy) {
          if (!axis(1, dy)) continue;
          for (int dx = -1; dx <= 1; ++dx)
            if (axis(0, dx)) emit();
        }
      }
    }
  }

  // Computes the order that sorts `s` by (cell, kind) with a counting sort. The caller applies it
  // to every array (ParticlePermuter), then `begin` indexes the sorted store.
  const std::vector<std::uint32_t>& sort_order(const ParticleStore<D>& s) {
    const std::size_t np = s.size();
    const std::size_t nkeys = 2 * grid.num_cells();
    keys_.resize(np);
    begin.assign(nkeys + 1, 0);
    for (std::size_t i = 0; i < np; ++i) {
      std::array<int, D> c;
      for (int d = 0; d < D; ++d) c[d] = grid.coord(d, s.pos[d][i]);
      const std::uint32_t key = std::uint32_t(2 * grid.linear(c) + s.kind[i]);
      keys_[i] = key;
      ++begin[key + 1];
    }
    for (std::size_t k = 0; k < nkeys; ++k) begin[k + 1] += begin[k];
    cursor_.assign(begin.begin(), begin.end() - 1);
    order_.resize(np);
    for (std::size_t i = 0; i < np; ++i) order_[cursor_[keys_[i]]++] = std::uint32_t(i);
    return order_;
  }

  // Calls visit(first, last, shift) for every contiguous index range of candidate neighbours of a
  // particle in cell `c`; shift (m, per axis) is added to r_a - r_b for that range. With
  // fluid_only, only the fluid part of each cell is visited.
  template <class Visit>
  void for_each_range(const std::array<int, D>& c, bool fluid_only, Visit&& visit) const {
    if constexpr (D == 2) {
      for (int dy = -1; dy <= 1; ++dy) {
        std::array<double, D> shift{0, 0};
        int cy = c[1] + dy;
        if (!wrap(1, cy, shift[1])) continue;
        row(c[0], std::size_t(cy) * grid.n[0], shift, fluid_only, visit);
      }
    } else {
      for (int dz = -1; dz <= 1; ++dz) {
        std::array<double, D> shift{0, 0, 0};
        int cz = c[2] + dz;
        if (!wrap(2, cz, shift[2])) continue;
        for (int dy = -1; dy <= 1; ++dy) {
          shift[1] = 0;
          int cy = c[1] + dy;
          if (!wrap(1, cy, shift[1])) continue;
          row(c[0], (std::size_t(cz) * grid.n[1] + std::size_t(cy)) * grid.n[0], shift,
              fluid_only, visit);
        }
      }
    }
  }

 private:
  // Wraps a neighbour cell coordinate on axis d; false when it lies outside a closed axis.
  bool wrap(int d, int& cc, double& shift) const {
    if (cc >= 0 && cc < grid.n[d]) return true;
    if (!grid.periodic[d]) return false;
    // A neighbour across the low end sits at x_b - L as seen from a: r_a - r_b gains +L.
    shift = cc < 0 ? grid.period[d] : -grid.period[d];
    cc = cc < 0 ? cc + grid.n[d] : cc - grid.n[d];
    return true;
  }

  template <class Visit>
  void row(int cx, std::size_t row_base, std::array<double, D> shift, bool fluid_only,
           Visit& visit) const {
    int x0 = cx - 1, x1 = cx + 1;
    if (!grid.periodic[0]) {
      x0 = std::max(x0, 0);
      x1 = std::min(x1, grid.n[0] - 1);
      span(row_base, x0, x1, shift, fluid_only, visit);
      return;
    }
    // Periodic in x: up to three pieces, each with its own shift.
    const double base = shift[0];
    if (x0 < 0) {
      shift[0] = base + grid.period[0];
      span(row_base, grid.n[0] - 1, grid.n[0] - 1, shift, fluid_only, visit);
      x0 = 0;
    }
    int hi = std::min(x1, grid.n[0] - 1);
    shift[0] = base;
    span(row_base, x0, hi, shift, fluid_only, visit);
    if (x1 >= grid.n[0]) {
      shift[0] = base - grid.period[0];
      span(row_base, 0, 0, shift, fluid_only, visit);
    }
  }

  template <class Visit>
  void span(std::size_t row_base, int x0, int x1, const std::array<double, D>& shift,
            bool fluid_only, Visit& visit) const {
    if (!fluid_only) {
      const std::uint32_t b0 = begin[2 * (row_base + x0)];
      const std::uint32_t b1 = begin[2 * (row_base + x1) + 2];
      if (b0 < b1) visit(b0, b1, shift);
      return;
    }
    for (int x = x0; x <= x1; ++x) {
      const std::uint32_t b0 = begin[2 * (row_base + x) + 1];
      const std::uint32_t b1 = begin[2 * (row_base + x) + 2];
      if (b0 < b1) visit(b0, b1, shift);
    }
  }

  std::vector<std::uint32_t> keys_, cursor_, order_;
};

}  // namespace sph
