// SPDX-License-Identifier: MIT
// HDF5 (C API) + XDMF + CSV writer of a run.
module;
#include <hdf5.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>
module rime.io;

namespace rime {

std::vector<Column> observer_columns() {
  return {{"t", "s"}, {"step", "1"}, {"dt", "s"}, {"spreading", "1 (R/R_d)"}, {"extent", "1 (R/R_d)"}, {"height", "m"},
          {"frozen_fraction", "1"}, {"icing_time", "s"}, {"bottom_temperature", "C"}, {"kinetic_energy", "J (J/m in 2-D)"},
          {"internal_energy", "J (J/m in 2-D)"}, {"heat_to_wall", "J (J/m in 2-D)"}, {"detached_fraction", "1"}};
}

namespace {
template <int D> std::vector<double> observer_row(const Snapshot<D>& s) {
  const auto& o = s.obs;
  return {s.t, static_cast<double>(s.step), s.dt, o.spreading, o.extent, o.height, o.frozen_fraction, o.icing_time,
          o.bottom_temperature, o.kinetic_energy, o.internal_energy, o.heat_to_wall, o.detached_fraction};
}

void check(herr_t status, const std::string& what) {
  if (status < 0) throw Error("HDF5: " + what + " failed");
}
hid_t checked(hid_t id, const std::string& what) {
  if (id < 0) throw Error("HDF5: " + what + " failed");
  return id;
}

void attribute(hid_t where, const std::string& name, double value, const std::string& unit) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = checked(H5Acreate2(where, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT), "attribute " + name);
  check(H5Awrite(a, H5T_NATIVE_DOUBLE, &value), "write attribute " + name);
  H5Aclose(a);
  H5Sclose(space);
  if (unit.empty()) return;
  const hid_t str = H5Tcopy(H5T_C_S1);
  H5Tset_size(str, unit.size());
  const hid_t s2 = H5Screate(H5S_SCALAR);
  const hid_t u = checked(H5Acreate2(where, (name + "_unit").c_str(), str, s2, H5P_DEFAULT, H5P_DEFAULT), "unit " + name);
  H5Awrite(u, str, unit.c_str());
  H5Aclose(u);
  H5Sclose(s2);
  H5Tclose(str);
}

// A chunked, deflated dataset of rows x cols written in one go.
template <class T>
void dataset(hid_t where, const std::string& name, hid_t type, const T* data, hsize_t rows, hsize_t cols) {
  hsize_t dims[2] = {rows, cols};
  const int rank = cols == 1 ? 1 : 2;
  const hid_t space = H5Screate_simple(rank, dims, nullptr);
  const hid_t plist = H5Pcreate(H5P_DATASET_CREATE);
  if (rows > 0) {
    hsize_t chunk[2] = {std::min<hsize_t>(rows, 65536), cols};
    H5Pset_chunk(plist, rank, chunk);
    H5Pset_deflate(plist, 4);
  }
  const hid_t d = checked(H5Dcreate2(where, name.c_str(), type, space, H5P_DEFAULT, plist, H5P_DEFAULT), "dataset " + name);
  if (rows > 0) check(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write " + name);
  H5Dclose(d);
  H5Pclose(plist);
  H5Sclose(space);
}
}  // namespace

template <int D> struct RunWriter<D>::Impl {
  std::filesystem::path dir;
  std::string stem;
  hid_t file = -1, fields = -1;
  std::vector<std::vector<double>> rows;
  struct Frame { double t; std::size_t n; std::string group; };
  std::vector<Frame> frames;
  bool closed = false;

  std::filesystem::path final(const char* ext) const { return dir / (stem + ext); }
  std::filesystem::path part(const char* ext) const { return dir / (stem + ext + std::string(".part")); }

  void write_table() {
    const auto cols = observer_columns();
    const hid_t g = checked(H5Gcreate2(file, "observers", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "group observers");
    for (std::size_t c = 0; c < cols.size(); ++c) {
      std::vector<double> column(rows.size());
      for (std::size_t r = 0; r < rows.size(); ++r) column[r] = rows[r][c];
      dataset(g, cols[c].name, H5T_NATIVE_DOUBLE, column.data(), rows.size(), 1);
    }
    H5Gclose(g);
    std::ofstream csv(part(".csv"));
    csv << "# rime observers of case '" << stem << "'; units:";
    for (const auto& c : cols) csv << ' ' << c.name << " [" << c.unit << ']';
    csv << '\n';
    for (std::size_t c = 0; c < cols.size(); ++c) csv << (c ? "," : "") << cols[c].name;
    csv << '\n';
    csv.precision(10);
    for (const auto& r : rows) {
      for (std::size_t c = 0; c < r.size(); ++c) csv << (c ? "," : "") << r[c];
      csv << '\n';
    }
  }

  void write_xdmf() const {
    std::ofstream x(part(".xmf"));
    const std::string h5 = stem + ".h5";
    x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& f : frames) {
      auto item = [&](const std::string& name, int cols, const char* number = "Float", int precision = 8) {
        std::ostringstream s;
        s << "<DataItem Dimensions=\"" << f.n << (cols > 1 ? " " + std::to_string(cols) : "") << "\" NumberType=\"" << number
          << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << h5 << ":" << f.group << "/" << name << "</DataItem>";
        return s.str();
      };
      x << "   <Grid Name=\"" << f.group << "\" GridType=\"Uniform\">\n    <Time Value=\"" << f.t << "\"/>\n"
        << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << f.n << "\"/>\n"
        << "    <Geometry GeometryType=\"" << (D == 2 ? "XY" : "XYZ") << "\">" << item("x", D) << "</Geometry>\n";
      for (const char* s : {"rho", "p", "T", "phi"})
        x << "    <Attribute Name=\"" << s << "\" AttributeType=\"Scalar\" Center=\"Node\">" << item(s, 1) << "</Attribute>\n";
      x << "    <Attribute Name=\"v\" AttributeType=\"Vector\" Center=\"Node\">" << item("v", D) << "</Attribute>\n"
        << "    <Attribute Name=\"kind\" AttributeType=\"Scalar\" Center=\"Node\">" << item("kind", 1, "UChar", 1) << "</Attribute>\n"
        << "   </Grid>\n";
    }
    x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  }
};

template <int D> RunWriter<D>::RunWriter(const std::string& dir, const std::string& stem, const Case<D>& c)
    : impl_(std::make_unique<Impl>()) {
  impl_->dir = dir;
  impl_->stem = stem;
  std::filesystem::create_directories(dir);
  impl_->file = checked(H5Fcreate(impl_->part(".h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                        "create " + impl_->part(".h5").string());
  const hid_t g = checked(H5Gcreate2(impl_->file, "case", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "group case");
  attribute(g, "dimension", D, "");
  attribute(g, "dx", c.dx, "m");
  attribute(g, "h_over_dx", c.model.h_over_dx, "1");
  attribute(g, "sigma", c.sigma, "N/m");
  attribute(g, "contact_angle", c.contact_angle_deg, "deg");
  attribute(g, "gravity", c.gravity, "m/s^2");
  attribute(g, "sound_speed", c.sound_speed > 0.0 ? c.sound_speed : default_sound_speed(c), "m/s");
  attribute(g, "droplet_radius", c.reference.droplet_radius, "m");
  attribute(g, "impact_speed", c.reference.impact_speed, "m/s");
  attribute(g, "alpha_pi", c.model.alpha_pi, "1");
  attribute(g, "delta", c.model.delta, "1");
  attribute(g, "beta_xsph", c.model.beta_xsph, "1");
  for (std::size_t b = 0; b < c.bodies.size(); ++b) {
    attribute(g, "body" + std::to_string(b) + "_temperature", c.bodies[b].temperature, "C");
    attribute(g, "body" + std::to_string(b) + "_material_rho", c.materials[c.bodies[b].material].rho, "kg/m^3");
    attribute(g, "body" + std::to_string(b) + "_material_lambda", c.materials[c.bodies[b].material].lambda_s, "W/(m K)");
  }
  H5Gclose(g);
  impl_->fields = checked(H5Gcreate2(impl_->file, "fields", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "group fields");
}

template <int D> RunWriter<D>::~RunWriter() {
  try { close(); } catch (...) {}  // a destructor must not throw; close() reports errors when called directly
}

template <int D> void RunWriter<D>::write_observers(const Snapshot<D>& s) { impl_->rows.push_back(observer_row(s)); }

template <int D> void RunWriter<D>::write_fields(const Snapshot<D>& s) {
  write_observers(s);
  char name[32];
  std::snprintf(name, sizeof name, "%06zu", impl_->frames.size());
  const hid_t g = checked(H5Gcreate2(impl_->fields, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "field group");
  attribute(g, "t", s.t, "s");
  const hsize_t n = s.x.size();
  dataset(g, "x", H5T_NATIVE_DOUBLE, s.x.data()->data(), n, D);
  dataset(g, "v", H5T_NATIVE_DOUBLE, s.v.data()->data(), n, D);
  dataset(g, "rho", H5T_NATIVE_DOUBLE, s.rho.data(), n, 1);
  dataset(g, "p", H5T_NATIVE_DOUBLE, s.p.data(), n, 1);
  dataset(g, "T", H5T_NATIVE_DOUBLE, s.T.data(), n, 1);
  dataset(g, "phi", H5T_NATIVE_DOUBLE, s.phi.data(), n, 1);
  dataset(g, "kind", H5T_NATIVE_UINT8, reinterpret_cast<const std::uint8_t*>(s.kind.data()), n, 1);
  H5Gclose(g);
  impl_->frames.push_back({s.t, n, std::string("/fields/") + name});
}

template <int D> void RunWriter<D>::close() {
  auto& m = *impl_;
  if (m.closed) return;
  m.closed = true;
  m.write_table();
  H5Gclose(m.fields);
  check(H5Fclose(m.file), "close " + m.part(".h5").string());
  m.write_xdmf();
  for (const char* ext : {".h5", ".xmf", ".csv"}) std::filesystem::rename(m.part(ext), m.final(ext));
}

template <int D> std::string RunWriter<D>::h5_path() const { return impl_->final(".h5").string(); }
template <int D> std::string RunWriter<D>::xdmf_path() const { return impl_->final(".xmf").string(); }
template <int D> std::string RunWriter<D>::csv_path() const { return impl_->final(".csv").string(); }
template <int D> std::size_t RunWriter<D>::field_snapshots() const { return impl_->frames.size(); }

template class RunWriter<2>;
template class RunWriter<3>;

}  // namespace rime
