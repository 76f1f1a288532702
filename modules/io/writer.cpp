// SPDX-License-Identifier: MIT
// HDF5 (C API) + XDMF + CSV writer of a run.
module;
#include <hdf5.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>
module rime.io;
#include "hdf5_util.hpp"  // in the purview: its helpers belong to rime.io

namespace rime {
using namespace h5;

std::vector<Column> observer_columns() {
  return {{"t", "s"}, {"step", "1"}, {"dt", "s"}, {"spreading", "1 (R/R_d)"}, {"extent", "1 (R/R_d)"}, {"height", "m"},
          {"frozen_fraction", "1"}, {"icing_time", "s"}, {"bottom_temperature", "C"}, {"kinetic_energy", "J (J/m in 2-D)"},
          {"internal_energy", "J (J/m in 2-D)"}, {"heat_to_wall", "J (J/m in 2-D)"}, {"detached_fraction", "1"},
          {"potential_energy", "J (J/m in 2-D)"}, {"surface_energy", "J (J/m in 2-D)"}, {"total_energy", "J (J/m in 2-D)"},
          {"connected_spreading", "1 (R/R_d)"}, {"lost_fraction", "1"}};
}

namespace {
template <int D> std::vector<double> observer_row(const Snapshot<D>& s) {
  const auto& o = s.obs;
  return {s.t, static_cast<double>(s.step), s.dt, o.spreading, o.extent, o.height, o.frozen_fraction, o.icing_time,
          o.bottom_temperature, o.kinetic_energy, o.internal_energy, o.heat_to_wall, o.detached_fraction,
          o.potential_energy, o.surface_energy, o.total_energy(), o.connected_spreading, o.lost_fraction};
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
  std::string notice;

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
        << "    <Attribute Name=\"id\" AttributeType=\"Scalar\" Center=\"Node\">" << item("id", 1, "UInt", 4) << "</Attribute>\n"
        << "   </Grid>\n";
    }
    x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  }
};

namespace {
template <int D> void write_case(hid_t file, const Case<D>& c) {
  const hid_t g = checked(H5Gcreate2(file, "case", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "group case");
  attribute(g, "dimension", D, "");
  attribute(g, "dx", c.dx, "m");
  attribute(g, "h_over_dx", c.model.h_over_dx, "1");
  attribute(g, "sigma", c.sigma, "N/m");
  attribute(g, "contact_angle", c.contact_angle_deg, "deg");
  attribute(g, "gravity", c.gravity, "m/s^2");
  attribute(g, "sound_speed", sound_speed_of(c), "m/s");
  attribute(g, "droplet_radius", c.reference.droplet_radius, "m");
  attribute(g, "impact_speed", c.reference.impact_speed, "m/s");
  attribute(g, "artificial_viscosity", c.model.artificial_viscosity, "1");
  // eq. 9's alpha as the kinematic viscosity it adds, beside the liquid's own mu / rho
  attribute(g, "artificial_kinematic_viscosity", artificial_viscosity_of(c), "m^2/s");
  attribute(g, "liquid_kinematic_viscosity", c.materials.at(0).mu / c.materials.at(0).rho, "m^2/s");
  attribute(g, "delta", c.model.delta, "1");
  attribute(g, "beta_xsph", c.model.beta_xsph, "1");
  attribute(g, "particle_shifting", c.model.particle_shifting, "1");
  attribute(g, "band_ramp", c.model.band_ramp, "1");
  for (std::size_t b = 0; b < c.bodies.size(); ++b) {
    attribute(g, "body" + std::to_string(b) + "_temperature", c.bodies[b].temperature, "C");
    attribute(g, "body" + std::to_string(b) + "_material_rho", c.materials[c.bodies[b].material].rho, "kg/m^3");
    attribute(g, "body" + std::to_string(b) + "_material_lambda", c.materials[c.bodies[b].material].lambda_s, "W/(m K)");
  }
  H5Gclose(g);
}
std::string frame_name(std::size_t k) {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu", k);
  return name;
}
}  // namespace

template <int D> RunWriter<D>::RunWriter(const std::string& dir, const std::string& stem, const Case<D>& c)
    : impl_(std::make_unique<Impl>()) {
  impl_->dir = dir;
  impl_->stem = stem;
  std::filesystem::create_directories(dir);
  impl_->file = checked(H5Fcreate(impl_->part(".h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                        "create " + impl_->part(".h5").string());
  write_case(impl_->file, c);
  impl_->fields = checked(H5Gcreate2(impl_->file, "fields", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "group fields");
}

template <int D>
RunWriter<D>::RunWriter(const std::string& dir, const std::string& stem, const Case<D>& c, const WriterState& resume)
    : impl_(std::make_unique<Impl>()) {
  auto& m = *impl_;
  m.dir = dir;
  m.stem = stem;
  namespace fs = std::filesystem;
  if (!fs::exists(m.part(".h5")) && fs::exists(m.final(".h5"))) fs::rename(m.final(".h5"), m.part(".h5"));
  m.file = fs::exists(m.part(".h5")) ? H5Fopen(m.part(".h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT) : -1;
  m.rows = resume.rows;
  if (m.file >= 0 && H5Lexists(m.file, "fields", H5P_DEFAULT) > 0) {
    m.fields = checked(H5Gopen2(m.file, "fields", H5P_DEFAULT), "open group fields");
    if (H5Lexists(m.file, "observers", H5P_DEFAULT) > 0) H5Ldelete(m.file, "observers", H5P_DEFAULT);
    for (std::size_t k = 0;; ++k) {  // snapshots written after the checkpoint are written again
      const std::string name = frame_name(k);
      if (H5Lexists(m.fields, name.c_str(), H5P_DEFAULT) <= 0) break;
      if (k >= resume.frame_t.size()) H5Ldelete(m.fields, name.c_str(), H5P_DEFAULT);
      else m.frames.push_back({resume.frame_t[k], static_cast<std::size_t>(resume.frame_n[k]), "/fields/" + name});
    }
    if (m.frames.size() < resume.frame_t.size())
      m.notice = "of " + std::to_string(resume.frame_t.size()) + " field snapshots before the checkpoint, " +
                 std::to_string(m.frames.size()) + " were found in " + m.part(".h5").string();
    return;
  }
  if (m.file >= 0) H5Fclose(m.file);
  if (fs::exists(m.part(".h5"))) {
    fs::rename(m.part(".h5"), m.dir / (stem + ".h5.corrupt"));
    m.notice = "the interrupted run's " + m.part(".h5").string() + " could not be opened; kept as " + stem +
               ".h5.corrupt, field snapshots start again at the checkpoint";
  } else {
    m.notice = "no " + m.part(".h5").string() + " to continue; field snapshots start again at the checkpoint";
  }
  m.file = checked(H5Fcreate(m.part(".h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), "create " + m.part(".h5").string());
  write_case(m.file, c);
  m.fields = checked(H5Gcreate2(m.file, "fields", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "group fields");
}

template <int D> WriterState RunWriter<D>::state() const {
  WriterState s{impl_->rows, {}, {}};
  for (const auto& f : impl_->frames) { s.frame_t.push_back(f.t); s.frame_n.push_back(static_cast<double>(f.n)); }
  return s;
}

template <int D> void RunWriter<D>::flush() {
  if (!impl_->closed) check(H5Fflush(impl_->file, H5F_SCOPE_GLOBAL), "flush " + impl_->part(".h5").string());
}

template <int D> const std::string& RunWriter<D>::notice() const { return impl_->notice; }

template <int D> RunWriter<D>::~RunWriter() {
  try { close(); } catch (...) {}  // a destructor must not throw; close() reports errors when called directly
}

template <int D> void RunWriter<D>::write_observers(const Snapshot<D>& s) { impl_->rows.push_back(observer_row(s)); }

template <int D> void RunWriter<D>::write_fields(const Snapshot<D>& s) {
  write_observers(s);
  const std::string name = frame_name(impl_->frames.size());
  const hid_t g = checked(H5Gcreate2(impl_->fields, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "field group");
  attribute(g, "t", s.t, "s");
  const hsize_t n = s.x.size();
  dataset(g, "x", H5T_NATIVE_DOUBLE, s.x.data()->data(), n, D);
  dataset(g, "v", H5T_NATIVE_DOUBLE, s.v.data()->data(), n, D);
  dataset(g, "rho", H5T_NATIVE_DOUBLE, s.rho.data(), n, 1);
  dataset(g, "p", H5T_NATIVE_DOUBLE, s.p.data(), n, 1);
  dataset(g, "T", H5T_NATIVE_DOUBLE, s.T.data(), n, 1);
  dataset(g, "phi", H5T_NATIVE_DOUBLE, s.phi.data(), n, 1);
  dataset(g, "kind", H5T_NATIVE_UINT8, reinterpret_cast<const std::uint8_t*>(s.kind.data()), n, 1);
  if (s.id.size() == n) {
    dataset(g, "id", H5T_NATIVE_UINT32, s.id.data(), n, 1);
  } else {  // a snapshot not made by simulate: the particles in their set-up order
    std::vector<std::uint32_t> id(n);
    std::iota(id.begin(), id.end(), 0u);
    dataset(g, "id", H5T_NATIVE_UINT32, id.data(), n, 1);
  }
  H5Gclose(g);
  impl_->frames.push_back({s.t, n, std::string("/fields/") + name});
  flush();
}

template <int D> void RunWriter<D>::write_parameters(const std::vector<ResolvedParameter>& parameters) {
  const hid_t file = impl_->file;
  if (H5Lexists(file, "parameters", H5P_DEFAULT) > 0) return;
  const hid_t g = checked(H5Gcreate2(file, "parameters", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "group parameters");
  const hid_t value = checked(H5Gcreate2(g, "value", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "group parameters/value");
  const hid_t source = checked(H5Gcreate2(g, "source", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "group parameters/source");
  for (const auto& p : parameters) {
    string_attribute(value, p.name, p.value);
    string_attribute(source, p.name, p.source);
  }
  H5Gclose(source);
  H5Gclose(value);
  H5Gclose(g);
  flush();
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
