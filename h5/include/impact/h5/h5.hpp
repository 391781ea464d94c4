/// \file h5.hpp
/// \brief A thin RAII layer over the HDF5 C API: owned handles, attributes,
///        whole datasets, and extendible row series flushed as they grow.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace impact::h5 {

/// \brief Raised on any HDF5 failure; the message names the file or object.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief An owned hid_t closed with the matching H5?close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer c) : id_(id), close_(c) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, -1)), close_(o.close_) {}
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, -1);
      close_ = o.close_;
    }
    return *this;
  }
  ~Handle() { reset(); }
  void reset() noexcept {
    if (id_ >= 0 && close_) close_(id_);
    id_ = -1;
  }
  [[nodiscard]] hid_t id() const noexcept { return id_; }
  [[nodiscard]] bool valid() const noexcept { return id_ >= 0; }

 private:
  hid_t id_ = -1;
  Closer close_ = nullptr;
};

/// \brief An HDF5 file, created (truncating) or opened read-only.
class File {
 public:
  static File create(const std::filesystem::path& path);
  static File open_read(const std::filesystem::path& path);
  [[nodiscard]] hid_t id() const noexcept { return h_.id(); }
  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  void flush() const;
  /// Create a group (and its parents).
  [[nodiscard]] Handle group(const std::string& name) const;
  [[nodiscard]] bool exists(const std::string& name) const;

 private:
  Handle h_;
  std::string path_;
};

// Attributes on any object (file, group, dataset). Writing replaces.
void write_attr(hid_t obj, const std::string& name, double v);
void write_attr(hid_t obj, const std::string& name, std::int64_t v);
void write_attr(hid_t obj, const std::string& name, const std::string& v);
[[nodiscard]] double read_attr_double(hid_t obj, const std::string& name);
[[nodiscard]] std::int64_t read_attr_int(hid_t obj, const std::string& name);
[[nodiscard]] std::string read_attr_string(hid_t obj, const std::string& name);
[[nodiscard]] bool has_attr(hid_t obj, const std::string& name);

/// Whole datasets: 1D, or 2D row-major with `cols` columns.
void write(hid_t loc, const std::string& name, const std::vector<double>& data, std::size_t cols = 1);
void write(hid_t loc, const std::string& name, const std::vector<std::uint8_t>& data);
void write(hid_t loc, const std::string& name, const std::vector<std::uint32_t>& data);
/// Reads a double dataset of any rank, row-major; `dims` receives its shape.
[[nodiscard]] std::vector<double> read(hid_t loc, const std::string& name,
                                       std::vector<hsize_t>* dims = nullptr);

/// \brief An extendible dataset of rows of `cols` doubles (a time series).
class Series {
 public:
  Series() = default;
  Series(hid_t loc, const std::string& name, std::size_t cols, std::size_t chunk_rows = 256);
  void append(const double* row);
  void append(double v) { append(&v); }
  [[nodiscard]] std::size_t rows() const noexcept { return rows_; }
  [[nodiscard]] hid_t id() const noexcept { return ds_.id(); }

 private:
  Handle ds_;
  std::size_t cols_ = 1;
  std::size_t rows_ = 0;
  std::string name_;
};

}  // namespace impact::h5
