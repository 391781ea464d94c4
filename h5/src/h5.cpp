/// \file h5.cpp
#include "impact/h5/h5.hpp"

namespace impact::h5 {

namespace {
void check(herr_t e, const std::string& what) {
  if (e < 0) throw Error("HDF5: " + what);
}
hid_t checked(hid_t id, const std::string& what) {
  if (id < 0) throw Error("HDF5: " + what);
  return id;
}
struct Quiet {  // HDF5 prints its own error stack unless told not to
  Quiet() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
const Quiet quiet_once;
}  // namespace

File File::create(const std::filesystem::path& path) {
  File f;
  f.path_ = path.string();
  f.h_ = Handle(checked(H5Fcreate(f.path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                        "cannot create " + f.path_),
                H5Fclose);
  return f;
}

File File::open_read(const std::filesystem::path& path) {
  File f;
  f.path_ = path.string();
  if (!std::filesystem::exists(path)) throw Error(f.path_ + ": no such file");
  f.h_ = Handle(checked(H5Fopen(f.path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT),
                        f.path_ + ": not a readable HDF5 file (truncated or corrupt?)"),
                H5Fclose);
  return f;
}

void File::flush() const { check(H5Fflush(h_.id(), H5F_SCOPE_GLOBAL), "flush " + path_); }

Handle File::group(const std::string& name) const {
  if (exists(name)) {
    return Handle(checked(H5Gopen2(h_.id(), name.c_str(), H5P_DEFAULT), "open group " + name),
                  H5Gclose);
  }
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(lcpl.id(), 1);
  return Handle(checked(H5Gcreate2(h_.id(), name.c_str(), lcpl.id(), H5P_DEFAULT, H5P_DEFAULT),
                        path_ + ": create group " + name),
                H5Gclose);
}

bool File::exists(const std::string& name) const {
  // Check each prefix so that a missing parent is not an error.
  std::size_t pos = 0;
  while (true) {
    pos = name.find('/', pos + 1);
    const std::string part = name.substr(0, pos);
    if (!part.empty() && part != "/" && H5Lexists(h_.id(), part.c_str(), H5P_DEFAULT) <= 0) return false;
    if (pos == std::string::npos) return true;
  }
}

namespace {
template <class T>
void write_scalar_attr(hid_t obj, const std::string& name, hid_t type, const T& v) {
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(checked(H5Acreate2(obj, name.c_str(), type, space.id(), H5P_DEFAULT, H5P_DEFAULT),
                   "create attribute " + name),
           H5Aclose);
  check(H5Awrite(a.id(), type, &v), "write attribute " + name);
}
}  // namespace

void write_attr(hid_t obj, const std::string& name, double v) {
  write_scalar_attr(obj, name, H5T_NATIVE_DOUBLE, v);
}
void write_attr(hid_t obj, const std::string& name, std::int64_t v) {
  write_scalar_attr(obj, name, H5T_NATIVE_INT64, v);
}
void write_attr(hid_t obj, const std::string& name, const std::string& v) {
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.id(), v.empty() ? 1 : v.size());
  H5Tset_strpad(type.id(), H5T_STR_NULLTERM);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(checked(H5Acreate2(obj, name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT),
                   "create attribute " + name),
           H5Aclose);
  const std::string buf = v.empty() ? std::string(1, '\0') : v;
  check(H5Awrite(a.id(), type.id(), buf.data()), "write attribute " + name);
}

bool has_attr(hid_t obj, const std::string& name) { return H5Aexists(obj, name.c_str()) > 0; }

double read_attr_double(hid_t obj, const std::string& name) {
  Handle a(checked(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "missing attribute " + name), H5Aclose);
  double v = 0.;
  check(H5Aread(a.id(), H5T_NATIVE_DOUBLE, &v), "read attribute " + name);
  return v;
}
std::int64_t read_attr_int(hid_t obj, const std::string& name) {
  Handle a(checked(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "missing attribute " + name), H5Aclose);
  std::int64_t v = 0;
  check(H5Aread(a.id(), H5T_NATIVE_INT64, &v), "read attribute " + name);
  return v;
}
std::string read_attr_string(hid_t obj, const std::string& name) {
  Handle a(checked(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "missing attribute " + name), H5Aclose);
  Handle type(H5Aget_type(a.id()), H5Tclose);
  const std::size_t n = H5Tget_size(type.id());
  std::string s(n, '\0');
  check(H5Aread(a.id(), type.id(), s.data()), "read attribute " + name);
  if (auto z = s.find('\0'); z != std::string::npos) s.resize(z);
  return s;
}

namespace {
template <class T>
void write_ds(hid_t loc, const std::string& name, hid_t type, const std::vector<T>& data,
              std::size_t cols) {
  const hsize_t dims[2] = {cols ? data.size() / cols : 0, cols};
  Handle space(H5Screate_simple(cols > 1 ? 2 : 1, dims, nullptr), H5Sclose);
  Handle ds(checked(H5Dcreate2(loc, name.c_str(), type, space.id(), H5P_DEFAULT, H5P_DEFAULT,
                               H5P_DEFAULT),
                    "create dataset " + name),
            H5Dclose);
  if (!data.empty()) check(H5Dwrite(ds.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()),
                           "write dataset " + name);
}
}  // namespace

void write(hid_t loc, const std::string& name, const std::vector<double>& data, std::size_t cols) {
  write_ds(loc, name, H5T_NATIVE_DOUBLE, data, cols);
}
void write(hid_t loc, const std::string& name, const std::vector<std::uint8_t>& data) {
  write_ds(loc, name, H5T_NATIVE_UINT8, data, 1);
}
void write(hid_t loc, const std::string& name, const std::vector<std::uint32_t>& data) {
  write_ds(loc, name, H5T_NATIVE_UINT32, data, 1);
}

std::vector<double> read(hid_t loc, const std::string& name, std::vector<hsize_t>* dims) {
  Handle ds(checked(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), "missing dataset " + name), H5Dclose);
  Handle space(H5Dget_space(ds.id()), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.id());
  std::vector<hsize_t> d(static_cast<std::size_t>(rank > 0 ? rank : 0));
  if (rank > 0) H5Sget_simple_extent_dims(space.id(), d.data(), nullptr);
  std::size_t n = 1;
  for (auto e : d) n *= e;
  std::vector<double> out(n);
  if (n) check(H5Dread(ds.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()),
               "read dataset " + name);
  if (dims) *dims = d;
  return out;
}

Series::Series(hid_t loc, const std::string& name, std::size_t cols, std::size_t chunk_rows)
    : cols_(cols), name_(name) {
  const int rank = cols > 1 ? 2 : 1;
  const hsize_t dims[2] = {0, cols};
  const hsize_t maxdims[2] = {H5S_UNLIMITED, cols};
  const hsize_t chunk[2] = {chunk_rows, cols};
  Handle space(H5Screate_simple(rank, dims, maxdims), H5Sclose);
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_chunk(dcpl.id(), rank, chunk);
  ds_ = Handle(checked(H5Dcreate2(loc, name.c_str(), H5T_NATIVE_DOUBLE, space.id(), H5P_DEFAULT,
                                  dcpl.id(), H5P_DEFAULT),
                       "create series " + name),
               H5Dclose);
}

void Series::append(const double* row) {
  const int rank = cols_ > 1 ? 2 : 1;
  const hsize_t newdims[2] = {rows_ + 1, cols_};
  check(H5Dset_extent(ds_.id(), newdims), "extend " + name_);
  Handle fspace(H5Dget_space(ds_.id()), H5Sclose);
  const hsize_t start[2] = {rows_, 0};
  const hsize_t count[2] = {1, cols_};
  H5Sselect_hyperslab(fspace.id(), H5S_SELECT_SET, start, nullptr, count, nullptr);
  Handle mspace(H5Screate_simple(rank, count, nullptr), H5Sclose);
  check(H5Dwrite(ds_.id(), H5T_NATIVE_DOUBLE, mspace.id(), fspace.id(), H5P_DEFAULT, row),
        "append " + name_);
  ++rows_;
}

}  // namespace impact::h5
