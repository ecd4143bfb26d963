#include "sph/io/checkpoint.hpp"

#include <hdf5.h>

#include "hdf5_types.hpp"

#include <cstdio>
#include <stdexcept>

namespace sph {
namespace {

template <class T>
void put(hid_t f, const char* name, const std::vector<T>& v) {
  const hsize_t dims[1] = {hsize_t(v.size())};
  const hid_t sp = H5Screate_simple(1, dims, nullptr);
  const hid_t ds = H5Dcreate2(f, name, h5::native<T>(), sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t e = ds < 0 ? -1 : H5Dwrite(ds, h5::native<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  if (ds >= 0) H5Dclose(ds);
  H5Sclose(sp);
  if (e < 0) throw std::runtime_error(std::string("checkpoint: cannot write ") + name);
}

template <class T>
std::vector<T> get(hid_t f, const char* name, std::size_t n) {
  std::vector<T> v(n);
  const hid_t ds = H5Dopen2(f, name, H5P_DEFAULT);
  if (ds < 0) throw std::runtime_error(std::string("checkpoint: no dataset ") + name);
  const hid_t sp = H5Dget_space(ds);
  hsize_t got = 0;
  H5Sget_simple_extent_dims(sp, &got, nullptr);
  H5Sclose(sp);
  if (got != n) {
    H5Dclose(ds);
    throw std::runtime_error(std::string("checkpoint: ") + name + " has the wrong size");
  }
  const herr_t e = H5Dread(ds, h5::native<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(ds);
  if (e < 0) throw std::runtime_error(std::string("checkpoint: cannot read ") + name);
  return v;
}

void put_attr(hid_t f, const char* name, double v) {
  const hid_t sp = H5Screate(H5S_SCALAR);
  const hid_t at = H5Acreate2(f, name, H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(at, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(at);
  H5Sclose(sp);
}

double get_attr(hid_t f, const char* name) {
  double v = 0;
  const hid_t at = H5Aopen(f, name, H5P_DEFAULT);
  if (at < 0) throw std::runtime_error(std::string("checkpoint: no attribute ") + name);
  H5Aread(at, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(at);
  return v;
}

}  // namespace

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  const std::string tmp = path + ".tmp";
  const hid_t f = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("cannot create " + tmp);
  try {
    put_attr(f, "time", c.time);
    put_attr(f, "steps", double(c.steps));
    put_attr(f, "particles", double(c.n));
    put(f, "pos", c.pos);
    put(f, "vel", c.vel);
    put(f, "vel_old", c.vel_old);
    put(f, "rho", c.rho);
    put(f, "rho_old", c.rho_old);
    put(f, "kind", c.kind);
    put(f, "body", c.body);
    if (!c.zone.empty()) put(f, "zone", c.zone);
  } catch (...) {
    H5Fclose(f);
    throw;
  }
  H5Fclose(f);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot rename " + tmp);
}

Checkpoint read_checkpoint(const std::string& path) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("cannot open checkpoint " + path);
  Checkpoint c;
  try {
    c.time = get_attr(f, "time");
    c.steps = long(get_attr(f, "steps"));
    c.n = std::size_t(get_attr(f, "particles"));
    c.pos = get<double>(f, "pos", 3 * c.n);
    c.vel = get<float>(f, "vel", 3 * c.n);
    c.vel_old = get<float>(f, "vel_old", 3 * c.n);
    c.rho = get<float>(f, "rho", c.n);
    c.rho_old = get<float>(f, "rho_old", c.n);
    c.kind = get<std::int32_t>(f, "kind", c.n);
    c.body = get<std::int32_t>(f, "body", c.n);
    if (H5Lexists(f, "zone", H5P_DEFAULT) > 0) c.zone = get<std::uint8_t>(f, "zone", c.n);
  } catch (...) {
    H5Fclose(f);
    throw;
  }
  H5Fclose(f);
  return c;
}

}  // namespace sph
