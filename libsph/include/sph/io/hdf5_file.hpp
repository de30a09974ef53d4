#pragma once
/// @file Small RAII wrappers over the HDF5 C API: files, groups, 1-D and N×3 datasets,
/// string and scalar attributes. Every HDF5 failure becomes an sph::IoError that names the
/// file, the object and HDF5's own reason; HDF5's automatic error printing is switched off
/// while these wrappers call into the library (and restored afterwards), so nothing is
/// printed. HDF5 (serial) is not thread-safe: use one thread per file.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "sph/core/types.hpp"

namespace sph::io::hdf5 {

/// HDF5 object identifier (hid_t is a 64-bit integer since HDF5 1.10); kept opaque here so
/// this header does not pull in <hdf5.h>.
using Hid = std::int64_t;

/// Any open HDF5 object that carries attributes (file root, group, dataset). Move-only;
/// closes its handle on destruction.
class Object {
 public:
  Object(const Object&) = delete;
  Object& operator=(const Object&) = delete;
  Object(Object&& other) noexcept;
  Object& operator=(Object&& other) noexcept;
  ~Object();

  /// Writes (or replaces) a string attribute (fixed-length, UTF-8, null-terminated).
  void setStringAttribute(const std::string& name, const std::string& value);
  /// Writes (or replaces) a scalar 64-bit float attribute.
  void setRealAttribute(const std::string& name, double value);
  /// Writes (or replaces) a scalar 64-bit integer attribute.
  void setIntAttribute(const std::string& name, std::int64_t value);

  bool hasAttribute(const std::string& name) const;
  /// @throws IoError if the attribute is missing or not of the asked type.
  std::string stringAttribute(const std::string& name) const;
  double realAttribute(const std::string& name) const;
  std::int64_t intAttribute(const std::string& name) const;

  /// The file this object lives in (for messages).
  const std::filesystem::path& fileName() const { return m_file; }
  /// Name of the object inside the file ("/" for the root, "/position", ...).
  const std::string& objectName() const { return m_name; }

 protected:
  enum class Kind { File, Group, Dataset };
  Object(Hid id, Kind kind, std::filesystem::path file, std::string name);
  Hid id() const { return m_id; }
  /// Closes the handle; reports failure (used by File::close, which must not stay silent).
  bool closeHandle() noexcept;
  /// Throws IoError "<file>: <what> '<object>': <HDF5 reason>".
  [[noreturn]] void fail(const std::string& what) const;

 private:
  Hid m_id = -1;
  Kind m_kind = Kind::Dataset;
  std::filesystem::path m_file;
  std::string m_name;
};

/// One dataset. Shapes are row-major: {N} or {N, 3}.
class Dataset : public Object {
 public:
  std::vector<std::size_t> shape() const;

 private:
  friend class Group;
  Dataset(Hid id, std::filesystem::path file, std::string name)
      : Object(id, Kind::Dataset, std::move(file), std::move(name)) {}
};

/// A group (or, through File, the root group): creates and reads datasets and sub-groups.
class Group : public Object {
 public:
  Group createGroup(const std::string& name);
  Group openGroup(const std::string& name) const;
  /// True if a link (dataset or group) of this name exists here.
  bool contains(const std::string& name) const;

  /// 1-D dataset of 64-bit floats.
  Dataset writeReals(const std::string& name, std::span<const double> data);
  /// 1-D dataset of 64-bit signed integers.
  Dataset writeInt64s(const std::string& name, std::span<const std::int64_t> data);
  /// 1-D dataset of unsigned bytes.
  Dataset writeUint8s(const std::string& name, std::span<const std::uint8_t> data);
  /// N×3 dataset of 64-bit floats, row i = data[i].
  Dataset writeVec3s(const std::string& name, std::span<const Vec3> data);

  /// Reads a 1-D dataset, converting to the asked type (exact when the stored type matches).
  /// @throws IoError if it is missing, not 1-D, or of a different type class.
  std::vector<double> readReals(const std::string& name) const;
  std::vector<std::int64_t> readInt64s(const std::string& name) const;
  std::vector<std::uint8_t> readUint8s(const std::string& name) const;
  /// Reads an N×3 float dataset.
  std::vector<Vec3> readVec3s(const std::string& name) const;

  Dataset openDataset(const std::string& name) const;

 protected:
  using Object::Object;

 private:
  std::string childName(const std::string& name) const;
  Dataset writeArray(const std::string& name, Hid fileType, Hid memType, std::size_t rows,
                     std::size_t cols, const void* data);
};

/// An HDF5 file; its root group. Close it explicitly after writing: close() reports errors
/// (a full disk shows up there), the destructor cannot.
class File : public Group {
 public:
  /// Creates (truncates) a file for writing.
  static File create(const std::filesystem::path& path);
  /// Opens an existing file read-only. @throws IoError if missing or not an HDF5 file.
  static File openReadOnly(const std::filesystem::path& path);

  /// Flushes and closes. @throws IoError on failure. Safe to call twice.
  void close();

 private:
  File(Hid id, std::filesystem::path path) : Group(id, Kind::File, std::move(path), "/") {}
};

}  // namespace sph::io::hdf5
