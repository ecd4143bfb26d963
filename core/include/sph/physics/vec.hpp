#pragma once
// Small fixed-size float vector for pair terms. Positions themselves are kept in double by the
// engine; a pair's separation r_ab is formed in double and only then narrowed to float, so the
// pair arithmetic keeps full float precision wherever the pair is in the domain.
#include "sph/physics/qualifiers.hpp"

namespace sph {

template <int D>
struct Vec {
  float c[D];

  SPH_HD float& operator[](int i) { return c[i]; }
  SPH_HD float operator[](int i) const { return c[i]; }

  SPH_HD static Vec zero() {
    Vec r{};
    for (int i = 0; i < D; ++i) r.c[i] = 0.f;
    return r;
  }
};

template <int D>
SPH_HD Vec<D> operator+(Vec<D> a, const Vec<D>& b) {
  for (int i = 0; i < D; ++i) a.c[i] += b.c[i];
  return a;
}
template <int D>
SPH_HD Vec<D> operator-(Vec<D> a, const Vec<D>& b) {
  for (int i = 0; i < D; ++i) a.c[i] -= b.c[i];
  return a;
}
template <int D>
SPH_HD Vec<D> operator*(float s, Vec<D> a) {
  for (int i = 0; i < D; ++i) a.c[i] *= s;
  return a;
}
template <int D>
SPH_HD Vec<D>& operator+=(Vec<D>& a, const Vec<D>& b) {
  for (int i = 0; i < D; ++i) a.c[i] += b.c[i];
  return a;
}
template <int D>
SPH_HD float dot(const Vec<D>& a, const Vec<D>& b) {
  float s = 0.f;
  for (int i = 0; i < D; ++i) s += a.c[i] * b.c[i];
  return s;
}

}  // namespace sph
