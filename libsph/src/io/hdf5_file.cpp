#include "sph/io/hdf5_file.hpp"

#include <hdf5.h>

#include <algorithm>
#include <limits>
#include <new>
#include <type_traits>
#include <utility>

#include "sph/core/error.hpp"

namespace sph::io::hdf5 {
namespace {

static_assert(std::is_same_v<Hid, hid_t>, "sph::io::hdf5::Hid must be HDF5's hid_t");

/// Switches HDF5's automatic error printing off for the lifetime of the guard and restores
/// whatever handler the application had installed afterwards.
class ErrorSilencer {
 public:
  ErrorSilencer() {
    m_saved = H5Eget_auto2(H5E_DEFAULT, &m_func, &m_data) >= 0;
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~ErrorSilencer() {
    if (m_saved) H5Eset_auto2(H5E_DEFAULT, m_func, m_data);
  }
  ErrorSilencer(const ErrorSilencer&) = delete;
  ErrorSilencer& operator=(const ErrorSilencer&) = delete;

 private:
  H5E_auto2_t m_func = nullptr;
  void* m_data = nullptr;
  bool m_saved = false;
};

/// The innermost (most specific) message of HDF5's current error stack, e.g. "file signature
/// not found"; empty when the stack is empty. Clears the stack.
std::string hdf5Reason() {
  std::string reason;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_DOWNWARD,
      [](unsigned /*n*/, const H5E_error2_t* err, void* data) -> herr_t {
        if (err != nullptr && err->desc != nullptr && err->desc[0] != '\0') {
          *static_cast<std::string*>(data) = err->desc;
        }
        return 0;
      },
      &reason);
  H5Eclear2(H5E_DEFAULT);
  return reason;
}

[[noreturn]] void failAt(const std::filesystem::path& file, const std::string& what,
                         const std::string& object) {
  const std::string reason = hdf5Reason();
  std::string msg = "HDF5 file '" + file.string() + "': " + what;
  if (!object.empty()) msg += " '" + object + "'";
  if (!reason.empty()) msg += ": " + reason;
  throw IoError(msg);
}

/// Owns a temporary HDF5 id (dataspace, datatype, attribute, property list, dataset).
class ScopedId {
 public:
  using Closer = herr_t (*)(hid_t);
  ScopedId(hid_t id, Closer closer) : m_id(id), m_closer(closer) {}
  ~ScopedId() {
    if (m_id >= 0) m_closer(m_id);
  }
  ScopedId(const ScopedId&) = delete;
  ScopedId& operator=(const ScopedId&) = delete;
  ScopedId(ScopedId&& other) noexcept : m_id(std::exchange(other.m_id, -1)), m_closer(other.m_closer) {}
  ScopedId& operator=(ScopedId&&) = delete;
  hid_t get() const { return m_id; }
  bool valid() const { return m_id >= 0; }

 private:
  hid_t m_id;
  Closer m_closer;
};

/// Reads a dataset of rank 1 (cols == 0) or N×cols into a vector of T.
template <typename T>
std::vector<T> readArray(hid_t loc, const std::filesystem::path& file, const std::string& object,
                         const std::string& localName, hid_t memType, H5T_class_t expectedClass,
                         std::size_t cols) {
  const ErrorSilencer quiet;
  if (H5Lexists(loc, localName.c_str(), H5P_DEFAULT) <= 0) failAt(file, "missing dataset", object);
  const ScopedId ds(H5Dopen2(loc, localName.c_str(), H5P_DEFAULT), H5Dclose);
  if (!ds.valid()) failAt(file, "cannot open dataset", object);
  const ScopedId type(H5Dget_type(ds.get()), H5Tclose);
  if (!type.valid()) failAt(file, "cannot read the type of dataset", object);
  if (H5Tget_class(type.get()) != expectedClass) failAt(file, "unexpected element type in dataset", object);
  const ScopedId space(H5Dget_space(ds.get()), H5Sclose);
  if (!space.valid()) failAt(file, "cannot read the shape of dataset", object);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  const int wantRank = cols == 0 ? 1 : 2;
  if (rank != wantRank) {
    failAt(file, "dataset has rank " + std::to_string(rank) + ", expected " + std::to_string(wantRank),
           object);
  }
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  if (cols != 0 && dims[1] != cols) {
    failAt(file, "dataset has " + std::to_string(dims[1]) + " columns, expected " + std::to_string(cols),
           object);
  }
  const std::size_t perRow = cols == 0 ? 1 : cols;
  if (dims[0] > std::numeric_limits<std::size_t>::max() / (perRow * sizeof(T))) {
    failAt(file, "dataset too large", object);
  }
  std::vector<T> out;
  try {
    out.resize(static_cast<std::size_t>(dims[0]) * perRow);
  } catch (const std::bad_alloc&) {
    failAt(file, "not enough memory to read dataset", object);
  }
  if (!out.empty() && H5Dread(ds.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0) {
    failAt(file, "cannot read dataset", object);
  }
  return out;
}

/// File-access properties: on file systems without flock() support (some NFS and Lustre
/// mounts on clusters) HDF5 ≥ 1.10 refuses to open files unless told to ignore locking.
ScopedId fileAccessProperties(const std::filesystem::path& path) {
  ScopedId fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  if (!fapl.valid()) failAt(path, "cannot set up file access properties for", "");
#if H5_VERSION_GE(1, 10, 7)
  if (H5Pset_file_locking(fapl.get(), true, true) < 0) failAt(path, "cannot set file locking for", "");
#endif
  return fapl;
}

}  // namespace

// ---- Object ---------------------------------------------------------------------------------

Object::Object(Hid id, Kind kind, std::filesystem::path file, std::string name)
    : m_id(id), m_kind(kind), m_file(std::move(file)), m_name(std::move(name)) {}

Object::Object(Object&& other) noexcept
    : m_id(std::exchange(other.m_id, -1)), m_kind(other.m_kind), m_file(std::move(other.m_file)),
      m_name(std::move(other.m_name)) {}

Object& Object::operator=(Object&& other) noexcept {
  if (this != &other) {
    closeHandle();
    m_id = std::exchange(other.m_id, -1);
    m_kind = other.m_kind;
    m_file = std::move(other.m_file);
    m_name = std::move(other.m_name);
  }
  return *this;
}

Object::~Object() { closeHandle(); }

bool Object::closeHandle() noexcept {
  if (m_id < 0) return true;
  const ErrorSilencer quiet;
  herr_t status = 0;
  switch (m_kind) {
    case Kind::File: status = H5Fclose(m_id); break;
    case Kind::Group: status = H5Gclose(m_id); break;
    case Kind::Dataset: status = H5Dclose(m_id); break;
  }
  m_id = -1;
  return status >= 0;
}

void Object::fail(const std::string& what) const { failAt(m_file, what, m_name); }

namespace {

/// Opens the attribute `name` of `obj` for writing, replacing an existing one.
hid_t createAttribute(hid_t obj, const std::string& name, hid_t type, hid_t space) {
  if (H5Aexists(obj, name.c_str()) > 0 && H5Adelete(obj, name.c_str()) < 0) return -1;
  return H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
}

}  // namespace

void Object::setStringAttribute(const std::string& name, const std::string& value) {
  const ErrorSilencer quiet;
  const ScopedId type(H5Tcopy(H5T_C_S1), H5Tclose);
  if (!type.valid() || H5Tset_size(type.get(), value.size() + 1) < 0 ||
      H5Tset_strpad(type.get(), H5T_STR_NULLTERM) < 0 || H5Tset_cset(type.get(), H5T_CSET_UTF8) < 0) {
    fail("cannot make string type for attribute '" + name + "' of");
  }
  const ScopedId space(H5Screate(H5S_SCALAR), H5Sclose);
  const ScopedId attr(createAttribute(m_id, name, type.get(), space.get()), H5Aclose);
  if (!attr.valid() || H5Awrite(attr.get(), type.get(), value.c_str()) < 0) {
    fail("cannot write attribute '" + name + "' of");
  }
}

void Object::setRealAttribute(const std::string& name, double value) {
  const ErrorSilencer quiet;
  const ScopedId space(H5Screate(H5S_SCALAR), H5Sclose);
  const ScopedId attr(createAttribute(m_id, name, H5T_IEEE_F64LE, space.get()), H5Aclose);
  if (!attr.valid() || H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, &value) < 0) {
    fail("cannot write attribute '" + name + "' of");
  }
}

void Object::setIntAttribute(const std::string& name, std::int64_t value) {
  const ErrorSilencer quiet;
  const ScopedId space(H5Screate(H5S_SCALAR), H5Sclose);
  const ScopedId attr(createAttribute(m_id, name, H5T_STD_I64LE, space.get()), H5Aclose);
  if (!attr.valid() || H5Awrite(attr.get(), H5T_NATIVE_INT64, &value) < 0) {
    fail("cannot write attribute '" + name + "' of");
  }
}

bool Object::hasAttribute(const std::string& name) const {
  const ErrorSilencer quiet;
  return H5Aexists(m_id, name.c_str()) > 0;
}

std::string Object::stringAttribute(const std::string& name) const {
  const ErrorSilencer quiet;
  if (H5Aexists(m_id, name.c_str()) <= 0) fail("missing attribute '" + name + "' on");
  const ScopedId attr(H5Aopen(m_id, name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) fail("cannot open attribute '" + name + "' of");
  const ScopedId fileType(H5Aget_type(attr.get()), H5Tclose);
  if (!fileType.valid() || H5Tget_class(fileType.get()) != H5T_STRING) {
    fail("attribute '" + name + "' is not a string on");
  }
  const ScopedId space(H5Aget_space(attr.get()), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) != 1) fail("attribute '" + name + "' is not a scalar on");

  if (H5Tis_variable_str(fileType.get()) > 0) {
    const ScopedId memType(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(memType.get(), H5T_VARIABLE);
    char* text = nullptr;
    if (H5Aread(attr.get(), memType.get(), &text) < 0) fail("cannot read attribute '" + name + "' of");
    std::string out = text != nullptr ? std::string(text) : std::string();
    H5free_memory(text);
    return out;
  }
  const std::size_t size = H5Tget_size(fileType.get());
  std::string buffer(size, '\0');
  if (size > 0 && H5Aread(attr.get(), fileType.get(), buffer.data()) < 0) {
    fail("cannot read attribute '" + name + "' of");
  }
  const auto end = buffer.find('\0');
  if (end != std::string::npos) buffer.resize(end);
  return buffer;
}

namespace {

template <typename T>
T readScalarAttribute(hid_t obj, const std::string& name, hid_t memType, H5T_class_t cls,
                      const std::filesystem::path& file, const std::string& object) {
  const ErrorSilencer quiet;
  if (H5Aexists(obj, name.c_str()) <= 0) failAt(file, "missing attribute '" + name + "' on", object);
  const ScopedId attr(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) failAt(file, "cannot open attribute '" + name + "' of", object);
  const ScopedId type(H5Aget_type(attr.get()), H5Tclose);
  if (!type.valid() || H5Tget_class(type.get()) != cls) {
    failAt(file, "attribute '" + name + "' has an unexpected type on", object);
  }
  const ScopedId space(H5Aget_space(attr.get()), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) != 1) {
    failAt(file, "attribute '" + name + "' is not a scalar on", object);
  }
  T value{};
  if (H5Aread(attr.get(), memType, &value) < 0) failAt(file, "cannot read attribute '" + name + "' of", object);
  return value;
}

}  // namespace

double Object::realAttribute(const std::string& name) const {
  return readScalarAttribute<double>(m_id, name, H5T_NATIVE_DOUBLE, H5T_FLOAT, m_file, m_name);
}

std::int64_t Object::intAttribute(const std::string& name) const {
  return readScalarAttribute<std::int64_t>(m_id, name, H5T_NATIVE_INT64, H5T_INTEGER, m_file, m_name);
}

// ---- Dataset --------------------------------------------------------------------------------

std::vector<std::size_t> Dataset::shape() const {
  const ErrorSilencer quiet;
  const ScopedId space(H5Dget_space(id()), H5Sclose);
  const int rank = space.valid() ? H5Sget_simple_extent_ndims(space.get()) : -1;
  if (rank < 0) fail("cannot read the shape of dataset");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return {dims.begin(), dims.end()};
}

// ---- Group ----------------------------------------------------------------------------------

std::string Group::childName(const std::string& name) const {
  return objectName() == "/" ? "/" + name : objectName() + "/" + name;
}

Group Group::createGroup(const std::string& name) {
  const ErrorSilencer quiet;
  const hid_t g = H5Gcreate2(id(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) failAt(fileName(), "cannot create group", childName(name));
  return Group(g, Kind::Group, fileName(), childName(name));
}

Group Group::openGroup(const std::string& name) const {
  const ErrorSilencer quiet;
  if (H5Lexists(id(), name.c_str(), H5P_DEFAULT) <= 0) failAt(fileName(), "missing group", childName(name));
  const hid_t g = H5Gopen2(id(), name.c_str(), H5P_DEFAULT);
  if (g < 0) failAt(fileName(), "cannot open group", childName(name));
  return Group(g, Kind::Group, fileName(), childName(name));
}

bool Group::contains(const std::string& name) const {
  const ErrorSilencer quiet;
  return H5Lexists(id(), name.c_str(), H5P_DEFAULT) > 0;
}

Dataset Group::openDataset(const std::string& name) const {
  const ErrorSilencer quiet;
  if (H5Lexists(id(), name.c_str(), H5P_DEFAULT) <= 0) failAt(fileName(), "missing dataset", childName(name));
  const hid_t ds = H5Dopen2(id(), name.c_str(), H5P_DEFAULT);
  if (ds < 0) failAt(fileName(), "cannot open dataset", childName(name));
  return Dataset(ds, fileName(), childName(name));
}

Dataset Group::writeArray(const std::string& name, Hid fileType, Hid memType, std::size_t rows,
                          std::size_t cols, const void* data) {
  const ErrorSilencer quiet;
  const hsize_t dims[2] = {static_cast<hsize_t>(rows), static_cast<hsize_t>(cols)};
  const ScopedId space(H5Screate_simple(cols == 0 ? 1 : 2, dims, nullptr), H5Sclose);
  if (!space.valid()) failAt(fileName(), "cannot make the dataspace of dataset", childName(name));
  if (H5Lexists(id(), name.c_str(), H5P_DEFAULT) > 0) {
    failAt(fileName(), "dataset already exists", childName(name));
  }
  const hid_t ds = H5Dcreate2(id(), name.c_str(), fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (ds < 0) failAt(fileName(), "cannot create dataset", childName(name));
  Dataset out(ds, fileName(), childName(name));
  if (rows > 0 && H5Dwrite(ds, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
    failAt(fileName(), "cannot write dataset", childName(name));
  }
  return out;
}

Dataset Group::writeReals(const std::string& name, std::span<const double> data) {
  return writeArray(name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data.size(), 0, data.data());
}

Dataset Group::writeInt64s(const std::string& name, std::span<const std::int64_t> data) {
  return writeArray(name, H5T_STD_I64LE, H5T_NATIVE_INT64, data.size(), 0, data.data());
}

Dataset Group::writeUint8s(const std::string& name, std::span<const std::uint8_t> data) {
  return writeArray(name, H5T_STD_U8LE, H5T_NATIVE_UINT8, data.size(), 0, data.data());
}

Dataset Group::writeVec3s(const std::string& name, std::span<const Vec3> data) {
  // Copy into one flat row-major buffer rather than relying on the layout of std::vector<Vec3>.
  std::vector<double> flat(3 * data.size());
  for (std::size_t i = 0; i < data.size(); ++i) {
    flat[3 * i + 0] = data[i].x();
    flat[3 * i + 1] = data[i].y();
    flat[3 * i + 2] = data[i].z();
  }
  return writeArray(name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data.size(), 3, flat.data());
}

std::vector<double> Group::readReals(const std::string& name) const {
  return readArray<double>(id(), fileName(), childName(name), name, H5T_NATIVE_DOUBLE, H5T_FLOAT, 0);
}

std::vector<std::int64_t> Group::readInt64s(const std::string& name) const {
  return readArray<std::int64_t>(id(), fileName(), childName(name), name, H5T_NATIVE_INT64, H5T_INTEGER, 0);
}

std::vector<std::uint8_t> Group::readUint8s(const std::string& name) const {
  return readArray<std::uint8_t>(id(), fileName(), childName(name), name, H5T_NATIVE_UINT8, H5T_INTEGER, 0);
}

std::vector<Vec3> Group::readVec3s(const std::string& name) const {
  const std::vector<double> flat =
      readArray<double>(id(), fileName(), childName(name), name, H5T_NATIVE_DOUBLE, H5T_FLOAT, 3);
  std::vector<Vec3> out(flat.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = Vec3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
  return out;
}

// ---- File -----------------------------------------------------------------------------------

File File::create(const std::filesystem::path& path) {
  const ErrorSilencer quiet;
  // The 1.8 file format: checksummed metadata (a damaged file is detected, not misread) and
  // dense attribute storage (the resolved-config attribute may exceed 64 KiB); readable by
  // every HDF5 since 1.8, ParaView and h5py included.
  const ScopedId fapl = fileAccessProperties(path);
  const ScopedId fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
  if (!fcpl.valid() || H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_V18) < 0 ||
      H5Pset_attr_phase_change(fcpl.get(), 0, 0) < 0) {
    failAt(path, "cannot set up file properties for", "");
  }
  const hid_t f = H5Fcreate(path.string().c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get());
  if (f < 0) failAt(path, "cannot create file", "");
  return File(f, path);
}

File File::openReadOnly(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw IoError("HDF5 file '" + path.string() + "': no such file");
  }
  const ErrorSilencer quiet;
  const ScopedId fapl = fileAccessProperties(path);
  const hid_t f = H5Fopen(path.string().c_str(), H5F_ACC_RDONLY, fapl.get());
  if (f < 0) failAt(path, "cannot open (not an HDF5 file, or damaged)", "");
  return File(f, path);
}

void File::close() {
  if (id() < 0) return;
  {
    const ErrorSilencer quiet;
    unsigned intent = 0;
    const bool writable = H5Fget_intent(id(), &intent) >= 0 && (intent & H5F_ACC_RDWR) != 0;
    if (writable && H5Fflush(id(), H5F_SCOPE_LOCAL) < 0) {
      const std::string reason = hdf5Reason();
      closeHandle();
      throw IoError("HDF5 file '" + fileName().string() + "': cannot flush" + (reason.empty() ? "" : ": " + reason));
    }
  }
  if (!closeHandle()) throw IoError("HDF5 file '" + fileName().string() + "': cannot close");
}

}  // namespace sph::io::hdf5
