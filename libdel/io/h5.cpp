#include "libdel/io/h5.hpp"

#include <hdf5.h>

#include <cstdio>
#include <sstream>

#include "libdel/core/error.hpp"

static_assert(sizeof(hid_t) == sizeof(std::int64_t), "HDF5 1.10+ with 64-bit hid_t expected");

namespace del::h5 {
namespace {

// HDF5 prints its own error stack by default; our messages replace it. The setting is per
// library instance and idempotent, so it is applied wherever a file is opened.
void silence_hdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

template <class T>
hid_t native_type() {
  if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
  if constexpr (std::is_same_v<T, float>) return H5T_NATIVE_FLOAT;
  if constexpr (std::is_same_v<T, std::int32_t>) return H5T_NATIVE_INT32;
  if constexpr (std::is_same_v<T, std::int64_t>) return H5T_NATIVE_INT64;
  if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_NATIVE_UINT8;
}

template <class T>
const char* type_name() {
  if constexpr (std::is_same_v<T, double>) return "float64";
  if constexpr (std::is_same_v<T, float>) return "float32";
  if constexpr (std::is_same_v<T, std::int32_t>) return "int32";
  if constexpr (std::is_same_v<T, std::int64_t>) return "int64";
  if constexpr (std::is_same_v<T, std::uint8_t>) return "uint8";
}

std::string shape_str(const Dims& d) {
  std::ostringstream os;
  os << '(';
  for (std::size_t i = 0; i < d.size(); ++i) os << (i ? " x " : "") << (d[i] ? std::to_string(d[i]) : "any");
  os << ')';
  return os.str();
}

Id string_type() {
  Id t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t.get(), H5T_VARIABLE);
  H5Tset_cset(t.get(), H5T_CSET_UTF8);
  return t;
}

std::string join(const std::string& where, const std::string& name) {
  if (!where.empty() && where.back() == '/') return where + name;
  return where + "/" + name;
}

Id open_attr(const Group& g, const std::string& name) {
  DEL_REQUIRE(H5Aexists(g.id(), name.c_str()) > 0, g.where() << ": attribute '" << name << "' is missing");
  return Id(H5Aopen(g.id(), name.c_str(), H5P_DEFAULT), H5Aclose);
}

void write_attr(const Group& g, const std::string& name, hid_t type, hid_t space, const void* data) {
  if (H5Aexists(g.id(), name.c_str()) > 0) H5Adelete(g.id(), name.c_str());
  Id a(H5Acreate2(g.id(), name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  DEL_CHECK(a.valid() && H5Awrite(a.get(), type, data) >= 0, g.where() << ": cannot write attribute '" << name << "'");
}

}  // namespace

Id& Id::operator=(Id&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = -1;
  }
  return *this;
}

void Id::reset() {
  if (id_ >= 0 && close_) close_(id_);
  id_ = -1;
}

// ---------------------------------------------------------------- groups

Group Group::create_group(const std::string& name) const {
  Id g(H5Gcreate2(id(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  DEL_CHECK(g.valid(), where_ << ": cannot create group '" << name << "'");
  return {std::move(g), join(where_, name)};
}

Group Group::open_group(const std::string& name) const {
  DEL_REQUIRE(has(name), where_ << ": group '" << name << "' is missing");
  Id g(H5Gopen2(id(), name.c_str(), H5P_DEFAULT), H5Gclose);
  DEL_REQUIRE(g.valid(), join(where_, name) << ": is not a group");
  return {std::move(g), join(where_, name)};
}

bool Group::has(const std::string& name) const { return H5Lexists(id(), name.c_str(), H5P_DEFAULT) > 0; }

bool Group::has_attr(const std::string& name) const { return H5Aexists(id(), name.c_str()) > 0; }

template <Scalar T>
void Group::write(const std::string& name, std::span<const T> data, const Dims& dims) const {
  std::uint64_t n = 1;
  for (auto d : dims) n *= d;
  DEL_CHECK(n == data.size(), join(where_, name) << ": " << data.size() << " values for shape " << shape_str(dims));
  std::vector<hsize_t> hd(dims.begin(), dims.end());
  Id space(H5Screate_simple(static_cast<int>(hd.size()), hd.data(), nullptr), H5Sclose);
  // Large datasets are chunked and compressed losslessly; small ones stay contiguous.
  Id plist(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  if (n >= 4096 && !hd.empty() && hd[0] > 0) {
    std::vector<hsize_t> chunk = hd;
    std::uint64_t row = n / hd[0];
    chunk[0] = std::max<hsize_t>(1, std::min<hsize_t>(hd[0], 65536 / std::max<std::uint64_t>(1, row)));
    H5Pset_chunk(plist.get(), static_cast<int>(chunk.size()), chunk.data());
    H5Pset_shuffle(plist.get());
    H5Pset_deflate(plist.get(), 4);
  }
  Id d(H5Dcreate2(id(), name.c_str(), native_type<T>(), space.get(), H5P_DEFAULT, plist.get(), H5P_DEFAULT), H5Dclose);
  DEL_CHECK(d.valid(), join(where_, name) << ": cannot create dataset");
  if (n > 0)
    DEL_CHECK(H5Dwrite(d.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) >= 0,
              join(where_, name) << ": write failed");
}

void Group::write_strings(const std::string& name, const std::vector<std::string>& values) const {
  std::vector<const char*> ptrs;
  for (const auto& s : values) ptrs.push_back(s.c_str());
  hsize_t n = values.size();
  Id space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Id type = string_type();
  Id d(H5Dcreate2(id(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  DEL_CHECK(d.valid(), join(where_, name) << ": cannot create dataset");
  if (n > 0) H5Dwrite(d.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data());
}

Dims Group::dims(const std::string& name) const {
  DEL_REQUIRE(has(name), join(where_, name) << ": dataset is missing");
  Id d(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), H5Dclose);
  DEL_REQUIRE(d.valid(), join(where_, name) << ": is not a dataset");
  Id space(H5Dget_space(d.get()), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  DEL_REQUIRE(rank >= 0, join(where_, name) << ": unreadable dataspace");
  std::vector<hsize_t> hd(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), hd.data(), nullptr);
  return Dims(hd.begin(), hd.end());
}

template <Scalar T>
std::vector<T> Group::read(const std::string& name, const Dims& expected, Dims* found) const {
  const Dims d = dims(name);
  const std::string full = join(where_, name);
  if (!expected.empty()) {
    bool ok = expected.size() == d.size();
    for (std::size_t i = 0; ok && i < d.size(); ++i) ok = expected[i] == 0 || expected[i] == d[i];
    DEL_REQUIRE(ok, full << ": expected shape " << shape_str(expected) << ", found " << shape_str(d));
  }
  Id ds(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), H5Dclose);
  Id ftype(H5Dget_type(ds.get()), H5Tclose);
  const H5T_class_t cls = H5Tget_class(ftype.get());
  const bool want_float = std::is_floating_point_v<T>;
  DEL_REQUIRE((cls == H5T_FLOAT) == want_float && (cls == H5T_FLOAT || cls == H5T_INTEGER),
              full << ": expected " << type_name<T>() << " values, found another type");
  std::uint64_t n = 1;
  for (auto x : d) n *= x;
  std::vector<T> out(n);
  if (n > 0)
    DEL_REQUIRE(H5Dread(ds.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) >= 0,
                full << ": read failed (truncated or corrupt file?)");
  if (found) *found = d;
  return out;
}

std::vector<std::string> Group::read_strings(const std::string& name) const {
  const Dims d = dims(name);
  const std::string full = join(where_, name);
  DEL_REQUIRE(d.size() == 1, full << ": expected a 1-D string array");
  Id ds(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), H5Dclose);
  Id type = string_type();
  std::vector<char*> ptrs(d[0], nullptr);
  std::vector<std::string> out;
  if (d[0] == 0) return out;
  DEL_REQUIRE(H5Dread(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()) >= 0,
              full << ": expected strings");
  for (char* p : ptrs) out.emplace_back(p ? p : "");
  Id space(H5Dget_space(ds.get()), H5Sclose);
  H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, ptrs.data());
  return out;
}

std::vector<double> Group::read_rows(const std::string& name, std::uint64_t row0, std::uint64_t n_rows) const {
  const Dims d = dims(name);
  const std::string full = join(where_, name);
  DEL_REQUIRE(d.size() == 2, full << ": expected a 2-D dataset, found rank " << d.size());
  if (row0 >= d[0] || n_rows == 0) return {};
  n_rows = std::min<std::uint64_t>(n_rows, d[0] - row0);
  Id ds(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), H5Dclose);
  Id fspace(H5Dget_space(ds.get()), H5Sclose);
  hsize_t start[2] = {row0, 0}, count[2] = {n_rows, d[1]};
  H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start, nullptr, count, nullptr);
  Id mspace(H5Screate_simple(2, count, nullptr), H5Sclose);
  std::vector<double> out(n_rows * d[1]);
  DEL_REQUIRE(H5Dread(ds.get(), H5T_NATIVE_DOUBLE, mspace.get(), fspace.get(), H5P_DEFAULT, out.data()) >= 0,
              full << ": read of rows " << row0 << ".." << row0 + n_rows << " failed (truncated file?)");
  return out;
}

void Group::set_attr(const std::string& name, const std::string& value) const {
  Id type = string_type();
  Id space(H5Screate(H5S_SCALAR), H5Sclose);
  const char* p = value.c_str();
  write_attr(*this, name, type.get(), space.get(), &p);
}

void Group::set_attr(const std::string& name, double value) const {
  Id space(H5Screate(H5S_SCALAR), H5Sclose);
  write_attr(*this, name, H5T_NATIVE_DOUBLE, space.get(), &value);
}

void Group::set_attr(const std::string& name, std::int64_t value) const {
  Id space(H5Screate(H5S_SCALAR), H5Sclose);
  write_attr(*this, name, H5T_NATIVE_INT64, space.get(), &value);
}

void Group::set_attr(const std::string& name, const std::vector<double>& value) const {
  hsize_t n = value.size();
  Id space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  write_attr(*this, name, H5T_NATIVE_DOUBLE, space.get(), value.data());
}

std::string Group::attr_string(const std::string& name) const {
  Id a = open_attr(*this, name);
  Id ftype(H5Aget_type(a.get()), H5Tclose);
  DEL_REQUIRE(H5Tget_class(ftype.get()) == H5T_STRING, where_ << ": attribute '" << name << "' should be a string");
  if (H5Tis_variable_str(ftype.get()) > 0) {
    Id type = string_type();
    char* p = nullptr;
    DEL_REQUIRE(H5Aread(a.get(), type.get(), &p) >= 0, where_ << ": cannot read attribute '" << name << "'");
    std::string s = p ? p : "";
    H5free_memory(p);
    return s;
  }
  const std::size_t n = H5Tget_size(ftype.get());
  std::string s(n, '\0');
  H5Aread(a.get(), ftype.get(), s.data());
  s.resize(s.find('\0') == std::string::npos ? n : s.find('\0'));
  return s;
}

double Group::attr_double(const std::string& name) const {
  Id a = open_attr(*this, name);
  double v = 0;
  DEL_REQUIRE(H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v) >= 0,
              where_ << ": attribute '" << name << "' should be a number");
  return v;
}

std::int64_t Group::attr_int(const std::string& name) const {
  Id a = open_attr(*this, name);
  std::int64_t v = 0;
  DEL_REQUIRE(H5Aread(a.get(), H5T_NATIVE_INT64, &v) >= 0,
              where_ << ": attribute '" << name << "' should be an integer");
  return v;
}

std::vector<double> Group::attr_doubles(const std::string& name) const {
  Id a = open_attr(*this, name);
  Id space(H5Aget_space(a.get()), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  std::vector<double> v(static_cast<std::size_t>(std::max<hssize_t>(n, 0)));
  DEL_REQUIRE(H5Aread(a.get(), H5T_NATIVE_DOUBLE, v.data()) >= 0,
              where_ << ": attribute '" << name << "' should be numbers");
  return v;
}

template void Group::write<double>(const std::string&, std::span<const double>, const Dims&) const;
template void Group::write<float>(const std::string&, std::span<const float>, const Dims&) const;
template void Group::write<std::int32_t>(const std::string&, std::span<const std::int32_t>, const Dims&) const;
template void Group::write<std::int64_t>(const std::string&, std::span<const std::int64_t>, const Dims&) const;
template void Group::write<std::uint8_t>(const std::string&, std::span<const std::uint8_t>, const Dims&) const;
template std::vector<double> Group::read<double>(const std::string&, const Dims&, Dims*) const;
template std::vector<float> Group::read<float>(const std::string&, const Dims&, Dims*) const;
template std::vector<std::int32_t> Group::read<std::int32_t>(const std::string&, const Dims&, Dims*) const;
template std::vector<std::int64_t> Group::read<std::int64_t>(const std::string&, const Dims&, Dims*) const;
template std::vector<std::uint8_t> Group::read<std::uint8_t>(const std::string&, const Dims&, Dims*) const;

// ---------------------------------------------------------------- files

File::File(Id id, std::string path)
    : file_(std::move(id)),
      path_(std::move(path)),
      root_(Id(H5Gopen2(file_.get(), "/", H5P_DEFAULT), H5Gclose), path_ + ":/") {}

File File::create(const std::string& path) {
  silence_hdf5();
  Id f(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  DEL_REQUIRE(f.valid(), path << ": cannot create file (folder missing or not writable?)");
  return {std::move(f), path};
}

File File::open_read(const std::string& path) {
  silence_hdf5();
  std::FILE* probe = std::fopen(path.c_str(), "rb");
  DEL_REQUIRE(probe != nullptr, path << ": cannot open file (missing or unreadable)");
  std::fclose(probe);
  DEL_REQUIRE(H5Fis_hdf5(path.c_str()) > 0, path << ": not an HDF5 file (or truncated)");
  Id f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  DEL_REQUIRE(f.valid(), path << ": cannot open as HDF5 (truncated or corrupt?)");
  return {std::move(f), path};
}

File File::open_readwrite(const std::string& path) {
  silence_hdf5();
  DEL_REQUIRE(H5Fis_hdf5(path.c_str()) > 0, path << ": missing, not HDF5 or truncated");
  Id f(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
  DEL_REQUIRE(f.valid(), path << ": cannot open for writing");
  return {std::move(f), path};
}

void File::flush() const { H5Fflush(file_.get(), H5F_SCOPE_GLOBAL); }

void File::close() {
  root_ = Group(Id(), path_ + ":/");
  file_.reset();
}

// ---------------------------------------------------------------- appendable

Appendable::Appendable(const Group& where, const std::string& name, std::size_t columns, std::size_t chunk_rows)
    : where_(join(where.where(), name)), columns_(columns) {
  hsize_t dims[2] = {0, columns};
  hsize_t maxd[2] = {H5S_UNLIMITED, columns};
  hsize_t chunk[2] = {chunk_rows, columns};
  Id space(H5Screate_simple(2, dims, maxd), H5Sclose);
  Id plist(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_chunk(plist.get(), 2, chunk);
  dset_ =
      Id(H5Dcreate2(where.id(), name.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT, plist.get(), H5P_DEFAULT),
         H5Dclose);
  DEL_CHECK(dset_.valid(), where_ << ": cannot create extendible dataset");
}

Appendable Appendable::open(const Group& where, const std::string& name) {
  Appendable a;
  const Dims d = where.dims(name);
  a.where_ = join(where.where(), name);
  DEL_REQUIRE(d.size() == 2, a.where_ << ": expected a 2-D history dataset");
  a.rows_ = d[0];
  a.columns_ = d[1];
  a.dset_ = Id(H5Dopen2(where.id(), name.c_str(), H5P_DEFAULT), H5Dclose);
  return a;
}

void Appendable::append(std::span<const double> row) {
  DEL_CHECK(columns_ > 0 && row.size() % columns_ == 0 && !row.empty(),
            where_ << ": " << row.size() << " values do not make whole rows of " << columns_);
  const hsize_t n = row.size() / columns_;
  hsize_t newdims[2] = {rows_ + n, columns_};
  DEL_CHECK(H5Dset_extent(dset_.get(), newdims) >= 0, where_ << ": cannot extend");
  Id fspace(H5Dget_space(dset_.get()), H5Sclose);
  hsize_t start[2] = {rows_, 0}, count[2] = {n, columns_};
  H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start, nullptr, count, nullptr);
  Id mspace(H5Screate_simple(2, count, nullptr), H5Sclose);
  DEL_CHECK(H5Dwrite(dset_.get(), H5T_NATIVE_DOUBLE, mspace.get(), fspace.get(), H5P_DEFAULT, row.data()) >= 0,
            where_ << ": append failed");
  rows_ += n;
}

void Appendable::truncate(std::size_t rows) {
  if (rows >= rows_) return;
  hsize_t newdims[2] = {rows, columns_};
  DEL_CHECK(H5Dset_extent(dset_.get(), newdims) >= 0, where_ << ": cannot truncate");
  rows_ = rows;
}

}  // namespace del::h5
