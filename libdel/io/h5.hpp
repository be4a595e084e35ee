#pragma once
// Thin RAII wrappers over the HDF5 C library. Only libdel/io includes <hdf5.h>; the rest of the
// code sees Files, Groups and typed reads/writes. Every read names the file, the dataset and what
// was expected versus found when it fails (Exit::bad_input).
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace del::h5 {

using Dims = std::vector<std::uint64_t>;

/// An owned HDF5 identifier (file, group, dataset, ...), closed on destruction. Move-only.
class Id {
 public:
  Id() = default;
  Id(std::int64_t id, int (*close)(std::int64_t)) : id_(id), close_(close) {}
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  Id(Id&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Id& operator=(Id&& o) noexcept;
  ~Id() { reset(); }
  void reset();
  [[nodiscard]] std::int64_t get() const { return id_; }
  [[nodiscard]] bool valid() const { return id_ >= 0; }

 private:
  std::int64_t id_ = -1;
  int (*close_)(std::int64_t) = nullptr;
};

/// Element types the wrappers read and write.
template <class T>
concept Scalar = std::is_same_v<T, double> || std::is_same_v<T, float> || std::is_same_v<T, std::int32_t> ||
    std::is_same_v<T, std::int64_t> || std::is_same_v<T, std::uint8_t>;

/// A location (the file's root or a group) that datasets, groups and attributes hang from.
class Group {
 public:
  Group(Id id, std::string where) : id_(std::move(id)), where_(std::move(where)) {}

  /// "file.h5:/group" : used in every error message.
  [[nodiscard]] const std::string& where() const { return where_; }
  [[nodiscard]] std::int64_t id() const { return id_.get(); }

  [[nodiscard]] Group create_group(const std::string& name) const;
  [[nodiscard]] Group open_group(const std::string& name) const;
  [[nodiscard]] bool has(const std::string& name) const;
  [[nodiscard]] bool has_attr(const std::string& name) const;

  /// Writes a dataset of row-major data with the given shape (product of dims == data.size()).
  template <Scalar T>
  void write(const std::string& name, std::span<const T> data, const Dims& dims) const;
  template <Scalar T>
  void write(const std::string& name, const std::vector<T>& data, const Dims& dims) const {
    write(name, std::span<const T>(data), dims);
  }
  /// A 1-D dataset.
  template <Scalar T>
  void write(const std::string& name, const std::vector<T>& data) const {
    write(name, std::span<const T>(data), Dims{data.size()});
  }
  /// A string array dataset (labels and the like).
  void write_strings(const std::string& name, const std::vector<std::string>& values) const;

  /// Shape of a dataset; fails naming it when it is missing.
  [[nodiscard]] Dims dims(const std::string& name) const;
  /// Reads a whole dataset. `expected` gives the shape the caller needs; 0 in a slot means
  /// "any extent"; an empty `expected` accepts any shape. Mismatches fail naming both shapes.
  template <Scalar T>
  [[nodiscard]] std::vector<T> read(const std::string& name, const Dims& expected = {}, Dims* found = nullptr) const;
  [[nodiscard]] std::vector<std::string> read_strings(const std::string& name) const;
  /// Rows [row0, row0 + n_rows) of a 2-D double dataset (clipped at its end), row-major: for
  /// streaming through histories far larger than memory.
  [[nodiscard]] std::vector<double> read_rows(const std::string& name, std::uint64_t row0, std::uint64_t n_rows) const;

  void set_attr(const std::string& name, const std::string& value) const;
  void set_attr(const std::string& name, double value) const;
  void set_attr(const std::string& name, std::int64_t value) const;
  void set_attr(const std::string& name, const std::vector<double>& value) const;
  [[nodiscard]] std::string attr_string(const std::string& name) const;
  [[nodiscard]] double attr_double(const std::string& name) const;
  [[nodiscard]] std::int64_t attr_int(const std::string& name) const;
  [[nodiscard]] std::vector<double> attr_doubles(const std::string& name) const;

 private:
  Id id_;
  std::string where_;
};

/// An open HDF5 file. `create` truncates; `open_read` fails with Exit::bad_input, naming the
/// file, when it is missing, unreadable, not HDF5 or truncated.
class File {
 public:
  static File create(const std::string& path);
  static File open_read(const std::string& path);
  static File open_readwrite(const std::string& path);
  [[nodiscard]] const Group& root() const { return root_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  void flush() const;
  /// Closes the file now (every object opened from it must be closed first).
  void close();

 private:
  File(Id id, std::string path);
  Id file_;
  std::string path_;
  Group root_;
};

/// A 2-D dataset of doubles that grows by rows: chunked, extendible, flushed on demand, so that
/// a running job can be watched and a killed job keeps what it wrote (histories).
class Appendable {
 public:
  Appendable(const Group& where, const std::string& name, std::size_t columns, std::size_t chunk_rows = 256);
  /// Opens an existing appendable dataset (for resume).
  static Appendable open(const Group& where, const std::string& name);
  /// Appends whole rows: `rows.size()` must be a multiple of the column count.
  void append(std::span<const double> rows);
  /// Cuts the dataset back to `rows` rows (a resumed run discards what came after its checkpoint).
  void truncate(std::size_t rows);
  [[nodiscard]] std::size_t rows() const { return rows_; }
  [[nodiscard]] std::size_t columns() const { return columns_; }

 private:
  Appendable() = default;
  Id dset_;
  std::string where_;
  std::size_t columns_ = 0, rows_ = 0;
};

}  // namespace del::h5
