// SPDX-License-Identifier: MIT
// HDF5 (C API) helpers of rime.io, included in the purview of its implementation units after <hdf5.h>,
// <string> and <vector>: checked calls, attributes with units, and whole datasets written and read.
#pragma once

namespace rime::h5 {

inline void check(herr_t status, const std::string& what) {
  if (status < 0) throw Error("HDF5: " + what + " failed");
}
inline hid_t checked(hid_t id, const std::string& what) {
  if (id < 0) throw Error("HDF5: " + what + " failed");
  return id;
}

inline void attribute(hid_t where, const std::string& name, double value, const std::string& unit) {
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

inline std::vector<double> read_doubles(hid_t where, const std::string& name, std::size_t expected = 0) {
  const hid_t d = checked(H5Dopen2(where, name.c_str(), H5P_DEFAULT), "open dataset " + name);
  const hid_t space = H5Dget_space(d);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  std::vector<double> out(static_cast<std::size_t>(n));
  if (expected && out.size() != expected) throw Error("HDF5: dataset " + name + " holds " + std::to_string(n) + " values, expected " + std::to_string(expected));
  if (n > 0) check(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "read " + name);
  H5Sclose(space);
  H5Dclose(d);
  return out;
}

template <class T> std::vector<T> read_values(hid_t where, const std::string& name, std::size_t expected, hid_t type) {
  const hid_t d = checked(H5Dopen2(where, name.c_str(), H5P_DEFAULT), "open dataset " + name);
  const hid_t space = H5Dget_space(d);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  if (static_cast<std::size_t>(n) != expected) throw Error("HDF5: dataset " + name + " holds " + std::to_string(n) + " values, expected " + std::to_string(expected));
  std::vector<T> out(expected);
  if (n > 0) check(H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "read " + name);
  H5Sclose(space);
  H5Dclose(d);
  return out;
}

inline std::vector<std::uint8_t> read_bytes(hid_t where, const std::string& name, std::size_t expected) {
  return read_values<std::uint8_t>(where, name, expected, H5T_NATIVE_UINT8);
}

inline double read_attribute(hid_t where, const std::string& name) {
  const hid_t a = checked(H5Aopen(where, name.c_str(), H5P_DEFAULT), "open attribute " + name);
  double v = 0.0;
  check(H5Aread(a, H5T_NATIVE_DOUBLE, &v), "read attribute " + name);
  H5Aclose(a);
  return v;
}

inline void string_attribute(hid_t where, const std::string& name, const std::string& value) {
  const hid_t str = H5Tcopy(H5T_C_S1);
  H5Tset_size(str, std::max<std::size_t>(value.size(), 1));
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = checked(H5Acreate2(where, name.c_str(), str, space, H5P_DEFAULT, H5P_DEFAULT), "attribute " + name);
  check(H5Awrite(a, str, value.c_str()), "write attribute " + name);
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(str);
}

inline std::string read_string_attribute(hid_t where, const std::string& name) {
  const hid_t a = checked(H5Aopen(where, name.c_str(), H5P_DEFAULT), "open attribute " + name);
  const hid_t type = H5Aget_type(a);
  std::string v(H5Tget_size(type), '\0');
  check(H5Aread(a, type, v.data()), "read attribute " + name);
  H5Tclose(type);
  H5Aclose(a);
  while (!v.empty() && v.back() == '\0') v.pop_back();
  return v;
}

}  // namespace rime::h5
