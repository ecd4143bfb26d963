// Neighbour search against brute force on random particles, closed and periodic axes, 2D and 3D.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <utility>

#include "sph/engine/cell_list.hpp"

namespace {

template <int D>
void check_against_brute_force(std::array<bool, D> periodic, unsigned seed) {
  std::mt19937 rng(seed);
  const double support = 0.1;
  std::array<double, D> lo{}, hi{};
  for (int d = 0; d < D; ++d) {
    lo[d] = -0.3;
    hi[d] = 0.3 + 0.17 * d;  // not a multiple of the support
  }
  const std::size_t n = D == 2 ? 2000 : 4000;
  sph::ParticleStore<D> s;
  std::uniform_real_distribution<double> u(0, 1);
  for (int d = 0; d < D; ++d) s.pos[d].resize(n);
  s.kind.resize(n);
  s.rho.resize(n);
  s.id.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < D; ++d) s.pos[d][i] = lo[d] + (hi[d] - lo[d]) * u(rng);
    s.kind[i] = u(rng) < 0.3 ? 0 : 1;
    s.id[i] = std::uint32_t(i);
  }
  sph::CellList<D> cl;
  cl.grid = sph::CellGrid<D>::make(lo, hi, periodic, support);
  sph::ParticlePermuter<D> perm;
  perm.apply(s, cl.sort_order(s));
  cl.compute_offsets(s);

  // The separation the engine forms: cell-relative offsets and the cell's shift.
  auto sep2 = [&](std::size_t a, std::size_t b, const std::array<float, D>& shift) {
    double r2 = 0;
    for (int d = 0; d < D; ++d) {
      const double x = double(cl.offset[d][a]) + shift[d] - cl.offset[d][b];
      r2 += x * x;
    }
    return r2;
  };
  auto min_image2 = [&](std::size_t a, std::size_t b) {
    double r2 = 0;
    for (int d = 0; d < D; ++d) {
      double x = s.pos[d][a] - s.pos[d][b];
      if (periodic[d]) {
        const double L = hi[d] - lo[d];
        x -= L * std::round(x / L);
      }
      r2 += x * x;
    }
    return r2;
  };
  for (std::size_t a = 0; a < n; a += 7) {
    std::array<int, D> c;
    for (int d = 0; d < D; ++d) c[d] = cl.cell[d][a];
    for (bool fluid_only : {false, true}) {
      std::multiset<std::size_t> found;
      cl.for_each_cell(c, fluid_only, [&](std::uint32_t b0, std::uint32_t b1, const std::array<float, D>& sh) {
        for (std::uint32_t b = b0; b < b1; ++b)
          if (b != a && sep2(a, b, sh) < support * support) found.insert(b);
      });
      std::multiset<std::size_t> expect;
      for (std::size_t b = 0; b < n; ++b)
        if (b != a && min_image2(a, b) < support * support && (!fluid_only || s.kind[b] == 1)) expect.insert(b);
      ASSERT_EQ(found, expect) << "particle " << a << " fluid_only " << fluid_only;
    }
  }
}

TEST(CellList, MatchesBruteForce2D) { check_against_brute_force<2>({false, false}, 1); }
TEST(CellList, MatchesBruteForce2DPeriodicX) { check_against_brute_force<2>({true, false}, 2); }
TEST(CellList, MatchesBruteForce2DPeriodicBoth) { check_against_brute_force<2>({true, true}, 3); }
TEST(CellList, MatchesBruteForce3D) { check_against_brute_force<3>({false, false, false}, 4); }
TEST(CellList, MatchesBruteForce3DPeriodicXZ) { check_against_brute_force<3>({true, false, true}, 5); }
TEST(CellList, MatchesBruteForce3DPeriodicAll) { check_against_brute_force<3>({true, true, true}, 6); }

TEST(CellList, RejectsShortPeriodicAxis) {
  EXPECT_THROW((sph::CellGrid<2>::make({0, 0}, {0.25, 1}, {true, false}, 0.1)), std::invalid_argument);
}

TEST(CellList, KeyOrdersBoundaryBeforeFluid) {
  sph::ParticleStore<2> s;
  s.pos[0] = {0.05, 0.05, 0.05, 0.05};
  s.pos[1] = {0.05, 0.05, 0.05, 0.05};
  s.kind = {1, 0, 1, 0};
  s.rho.assign(4, 1);
  s.id = {0, 1, 2, 3};
  sph::CellList<2> cl;
  cl.grid = sph::CellGrid<2>::make({0, 0}, {1, 1}, {false, false}, 0.1);
  sph::ParticlePermuter<2> perm;
  perm.apply(s, cl.sort_order(s));
  EXPECT_EQ(s.kind, (std::vector<std::uint8_t>{0, 0, 1, 1}));
  EXPECT_EQ(cl.begin[1], 2u);
}

}  // namespace
