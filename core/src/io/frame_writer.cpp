#include "sph/io/frame_writer.hpp"

#include <hdf5.h>

#include "hdf5_types.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <stdexcept>

namespace sph {
namespace {

void check(herr_t e, const char* what) {
  if (e < 0) throw std::runtime_error(std::string("HDF5: ") + what);
}

// A text attribute of an object (a group, a dataset, the file's root), replaced if there.
void write_text_attribute(hid_t object, const char* name, const std::string& text) {
  if (H5Aexists(object, name) > 0) H5Adelete(object, name);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, std::max<std::size_t>(1, text.size()));
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  const hid_t sp = H5Screate(H5S_SCALAR);
  const hid_t at = H5Acreate2(object, name, type, sp, H5P_DEFAULT, H5P_DEFAULT);
  check(H5Awrite(at, type, text.empty() ? " " : text.data()), name);
  H5Aclose(at);
  H5Sclose(sp);
  H5Tclose(type);
}

// Each dataset says its unit (attribute "unit"; "1" for a number without one).
template <class T>
void write_dataset(hid_t group, const char* name, const std::vector<T>& v, hsize_t rows, hsize_t cols,
                   const char* unit) {
  hsize_t dims[2] = {rows, cols};
  const hid_t space = H5Screate_simple(cols > 1 ? 2 : 1, dims, nullptr);
  const hid_t ds = H5Dcreate2(group, name, h5::native<T>(), space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (ds < 0) throw std::runtime_error(std::string("HDF5: cannot create ") + name);
  check(H5Dwrite(ds, h5::native<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), name);
  write_text_attribute(ds, "unit", unit);
  H5Dclose(ds);
  H5Sclose(space);
}

template <class T>
std::vector<T> read_dataset(hid_t group, const char* name, std::size_t count) {
  std::vector<T> v(count);
  const hid_t ds = H5Dopen2(group, name, H5P_DEFAULT);
  if (ds < 0) throw std::runtime_error(std::string("HDF5: no dataset ") + name);
  check(H5Dread(ds, h5::native<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), name);
  H5Dclose(ds);
  return v;
}

// The particle count and time of an open frame group.
std::size_t frame_particles(hid_t group) {
  const hid_t ds = H5Dopen2(group, "Density", H5P_DEFAULT);
  const hid_t sp = H5Dget_space(ds);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(sp, &n, nullptr);
  H5Sclose(sp);
  H5Dclose(ds);
  return std::size_t(n);
}

double frame_time(hid_t group) {
  double t = 0;
  const hid_t at = H5Aopen(group, "Time", H5P_DEFAULT);
  H5Aread(at, H5T_NATIVE_DOUBLE, &t);
  H5Aclose(at);
  return t;
}

}  // namespace

std::string frame_group(int k) {
  char name[32];
  std::snprintf(name, sizeof name, "/Step#%06d", k);  // zero-padded: listed in time order
  return name;
}

namespace {

std::string base_name(const std::string& path) {
  const auto p = path.find_last_of('/');
  return p == std::string::npos ? path : path.substr(p + 1);
}

}  // namespace

FrameWriter::FrameWriter(const std::string& dir, const std::string& stem)
    : dir_(dir), stem_(stem), h5_path_(dir + "/" + stem + ".h5"), xdmf_path_(dir + "/" + stem + ".xdmf") {
  file_ = H5Fcreate(h5_path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throw std::runtime_error("cannot create " + h5_path_);
}

FrameWriter::FrameWriter(const std::string& dir, double keep_until, const std::string& stem)
    : dir_(dir), stem_(stem), h5_path_(dir + "/" + stem + ".h5"), xdmf_path_(dir + "/" + stem + ".xdmf") {
  file_ = H5Fopen(h5_path_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file_ < 0) {
    file_ = H5Fcreate(h5_path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file_ < 0) throw std::runtime_error("cannot create " + h5_path_);
    return;
  }
  for (int k = 0;; ++k) {
    const std::string gname = frame_group(k);
    if (H5Lexists(hid_t(file_), gname.c_str(), H5P_DEFAULT) <= 0) break;
    const hid_t g = H5Gopen2(hid_t(file_), gname.c_str(), H5P_DEFAULT);
    const double t = frame_time(g);
    const std::size_t n = frame_particles(g);
    const bool phase = H5Lexists(g, "Phase", H5P_DEFAULT) > 0;
    const bool ided = H5Lexists(g, "Id", H5P_DEFAULT) > 0;
    H5Gclose(g);
    if (t > keep_until * (1 + 1e-12) + 1e-300) {
      // This and every later frame are written again from the checkpoint on.
      for (int j = k;; ++j) {
        const std::string gj = frame_group(j);
        if (H5Lexists(hid_t(file_), gj.c_str(), H5P_DEFAULT) <= 0) break;
        H5Ldelete(hid_t(file_), gj.c_str(), H5P_DEFAULT);
      }
      break;
    }
    times_.push_back(t);
    counts_.push_back(n);
    phased_.push_back(phase);
    ided_.push_back(ided);
  }
  write_xdmf();
}

void FrameWriter::describe(const std::string& case_json, const std::string& software) {
  const hid_t root = H5Gopen2(hid_t(file_), "/", H5P_DEFAULT);
  if (!case_json.empty()) write_text_attribute(root, "case", case_json);
  write_text_attribute(root, "software", software);
  write_text_attribute(root, "time_unit", "s");
  write_text_attribute(root, "layout", "one group /Step#NNNNNN per frame, attribute Time (s); datasets say their unit");
  H5Gclose(root);
}

FrameWriter::~FrameWriter() {
  if (file_ >= 0) H5Fclose(hid_t(file_));
}

void FrameWriter::write(const Frame& f) {
  const int k = frames();
  const std::string gname = frame_group(k);
  const hid_t g = H5Gcreate2(hid_t(file_), gname.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) throw std::runtime_error("HDF5: cannot create group " + gname);
  std::vector<std::int32_t> index(f.n);
  std::iota(index.begin(), index.end(), 0);
  write_dataset(g, "Index", index, f.n, 1, "1");
  write_dataset(g, "Position", f.pos, f.n, 3, "m");
  write_dataset(g, "Velocity", f.vel, f.n, 3, "m/s");
  write_dataset(g, "Density", f.rho, f.n, 1, "kg/m^3");
  write_dataset(g, "Pressure", f.pressure, f.n, 1, "Pa");
  write_dataset(g, "Type", f.kind, f.n, 1, "1");
  if (!f.phase.empty()) write_dataset(g, "Phase", f.phase, f.n, 1, "1");
  if (!f.id.empty()) write_dataset(g, "Id", f.id, f.n, 1, "1");
  // The time as an attribute of the group.
  const hid_t sp = H5Screate(H5S_SCALAR);
  const hid_t at = H5Acreate2(g, "Time", H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT);
  check(H5Awrite(at, H5T_NATIVE_DOUBLE, &f.time), "Time");
  H5Aclose(at);
  H5Sclose(sp);
  H5Gclose(g);
  check(H5Fflush(hid_t(file_), H5F_SCOPE_GLOBAL), "flush");
  times_.push_back(f.time);
  counts_.push_back(f.n);
  phased_.push_back(!f.phase.empty());
  ided_.push_back(!f.id.empty());
  write_xdmf();
}

void FrameWriter::write_xdmf() const {
  const std::string h5 = base_name(h5_path_);
  const std::string tmp = xdmf_path_ + ".tmp";
  {
    std::ofstream x(tmp);
    x << "<?xml version=\"1.0\"?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n"
      << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    char tbuf[64];
    for (std::size_t k = 0; k < times_.size(); ++k) {
      const std::size_t n = counts_[k];
      const std::string at = h5 + ":" + frame_group(int(k)) + "/";
      std::snprintf(tbuf, sizeof tbuf, "%.9g", times_[k]);
      x << "      <Grid Name=\"step" << k << "\" GridType=\"Uniform\">\n"
        << "        <Time Value=\"" << tbuf << "\"/>\n"
        << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
        << "\" NodesPerElement=\"1\">\n"
        << "          <DataItem Dimensions=\"" << n << "\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">"
        << at << "Index</DataItem>\n        </Topology>\n"
        << "        <Geometry GeometryType=\"XYZ\">\n"
        << "          <DataItem Dimensions=\"" << n << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
        << at << "Position</DataItem>\n        </Geometry>\n";
      auto attr = [&](const char* name, const char* type, const char* dims, const char* num) {
        x << "        <Attribute Name=\"" << name << "\" AttributeType=\"" << type << "\" Center=\"Node\">\n"
          << "          <DataItem Dimensions=\"" << n << dims << "\" NumberType=\"" << num
          << "\" Precision=\"4\" Format=\"HDF\">" << at << name << "</DataItem>\n        </Attribute>\n";
      };
      attr("Velocity", "Vector", " 3", "Float");
      attr("Density", "Scalar", "", "Float");
      attr("Pressure", "Scalar", "", "Float");
      attr("Type", "Scalar", "", "Int");
      if (phased_[k]) attr("Phase", "Scalar", "", "Int");
      if (ided_[k]) attr("Id", "Scalar", "", "UInt");
      x << "      </Grid>\n";
    }
    x << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  }
  std::rename(tmp.c_str(), xdmf_path_.c_str());
}

Frame read_frame(const std::string& h5_path, int k) {
  const hid_t file = H5Fopen(h5_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error("cannot open " + h5_path);
  const std::string gname = frame_group(k);
  if (k < 0 || H5Lexists(file, gname.c_str(), H5P_DEFAULT) <= 0) {
    H5Fclose(file);
    throw std::out_of_range("no frame " + gname + " in " + h5_path);
  }
  const hid_t g = H5Gopen2(file, gname.c_str(), H5P_DEFAULT);
  if (g < 0) {
    H5Fclose(file);
    throw std::runtime_error("cannot open " + gname + " in " + h5_path);
  }
  Frame f;
  const std::size_t n = frame_particles(g);
  f.n = n;
  f.pos = read_dataset<double>(g, "Position", 3 * n);
  f.vel = read_dataset<float>(g, "Velocity", 3 * n);
  f.rho = read_dataset<float>(g, "Density", n);
  f.pressure = read_dataset<float>(g, "Pressure", n);
  f.kind = read_dataset<std::int32_t>(g, "Type", n);
  if (H5Lexists(g, "Phase", H5P_DEFAULT) > 0) f.phase = read_dataset<std::int32_t>(g, "Phase", n);
  if (H5Lexists(g, "Id", H5P_DEFAULT) > 0) f.id = read_dataset<std::uint32_t>(g, "Id", n);
  f.time = frame_time(g);
  H5Gclose(g);
  H5Fclose(file);
  return f;
}

std::vector<double> read_frame_times(const std::string& h5_path) {
  const hid_t file = H5Fopen(h5_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error("cannot open " + h5_path);
  std::vector<double> times;
  for (int k = 0;; ++k) {
    const std::string gname = frame_group(k);
    if (H5Lexists(file, gname.c_str(), H5P_DEFAULT) <= 0) break;
    const hid_t g = H5Gopen2(file, gname.c_str(), H5P_DEFAULT);
    times.push_back(frame_time(g));
    H5Gclose(g);
  }
  H5Fclose(file);
  return times;
}

}  // namespace sph
