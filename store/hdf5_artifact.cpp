#include "store/hdf5_artifact.h"

#include <hdf5.h>

#include <stdexcept>

namespace ppipe::store {
namespace {

// Closes an HDF5 handle when it leaves scope.
class Handle {
 public:
  Handle(hid_t id, herr_t (*closer)(hid_t)) : id_(id), closer_(closer) {}
  ~Handle() {
    if (id_ >= 0) closer_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*closer_)(hid_t);
};

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: " + what);
}

hid_t checked(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error("HDF5: " + what);
  return id;
}

// HDF5 prints a stack of errors to stderr by default; ppipe reports its own.
void silence_hdf5() {
  static bool done = false;
  if (!done) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    done = true;
  }
}

void write_dataset(hid_t file, const std::string& path, hid_t type, const void* data,
                   const std::vector<std::uint64_t>& shape) {
  std::vector<hsize_t> dims(shape.begin(), shape.end());
  Handle space(checked(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
                       "dataspace for " + path),
               H5Sclose);
  Handle links(checked(H5Pcreate(H5P_LINK_CREATE), "property list"), H5Pclose);
  check(H5Pset_create_intermediate_group(links.get(), 1), "intermediate groups");
  // No modification times in the object headers: the same data gives the
  // same bytes, so a recomputed result (`ppipe run --force`) that equals
  // the stored one is recognised as equal and leaves it alone.
  Handle creation(checked(H5Pcreate(H5P_DATASET_CREATE), "property list"), H5Pclose);
  check(H5Pset_obj_track_times(creation.get(), 0), "object times");
  Handle set(checked(H5Dcreate2(file, path.c_str(), type, space.get(), links.get(),
                                creation.get(), H5P_DEFAULT),
                     "create " + path),
             H5Dclose);
  check(H5Dwrite(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write " + path);
}

hid_t string_type() {
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  return type;
}

}  // namespace

Hdf5Writer::Hdf5Writer(const std::filesystem::path& file, const ArtifactIdentity& identity) {
  silence_hdf5();
  file_ = checked(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                  "cannot create " + file.string());
  write_attribute("ppipe_format_version", static_cast<double>(kArtifactFormatVersion));
  write_attribute("stage", identity.stage);
  write_attribute("stage_version", static_cast<double>(identity.stage_version));
  write_attribute("key", identity.key);
}

Hdf5Writer::~Hdf5Writer() {
  if (file_ >= 0) H5Fclose(file_);
}

void Hdf5Writer::close() {
  if (file_ >= 0) {
    herr_t status = H5Fclose(file_);
    file_ = -1;
    check(status, "close");
  }
}

void Hdf5Writer::write(const std::string& path, const std::vector<double>& values,
                       const std::vector<std::uint64_t>& shape) {
  write_dataset(file_, path, H5T_NATIVE_DOUBLE, values.data(), shape);
}

void Hdf5Writer::write(const std::string& path, const std::vector<std::int32_t>& values,
                       const std::vector<std::uint64_t>& shape) {
  write_dataset(file_, path, H5T_NATIVE_INT32, values.data(), shape);
}

void Hdf5Writer::write(const std::string& path, const std::vector<std::string>& values) {
  std::vector<const char*> pointers;
  for (const auto& v : values) pointers.push_back(v.c_str());
  Handle type(string_type(), H5Tclose);
  write_dataset(file_, path, type.get(), pointers.data(), {values.size()});
}

void Hdf5Writer::write_attribute(const std::string& name, double value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attribute(checked(H5Acreate2(file_, name.c_str(), H5T_NATIVE_DOUBLE, space.get(),
                                      H5P_DEFAULT, H5P_DEFAULT),
                           "attribute " + name),
                   H5Aclose);
  check(H5Awrite(attribute.get(), H5T_NATIVE_DOUBLE, &value), "attribute " + name);
}

void Hdf5Writer::write_attribute(const std::string& name, const std::string& value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle type(string_type(), H5Tclose);
  Handle attribute(checked(H5Acreate2(file_, name.c_str(), type.get(), space.get(), H5P_DEFAULT,
                                      H5P_DEFAULT),
                           "attribute " + name),
                   H5Aclose);
  const char* text = value.c_str();
  check(H5Awrite(attribute.get(), type.get(), &text), "attribute " + name);
}

Hdf5Reader::Hdf5Reader(const std::filesystem::path& file) : name_(file.string()) {
  silence_hdf5();
  file_ = checked(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "cannot open " + name_);
}

Hdf5Reader::~Hdf5Reader() {
  if (file_ >= 0) H5Fclose(file_);
}

ArtifactIdentity Hdf5Reader::identity() const {
  return {read_string_attribute("stage"),
          static_cast<int>(read_double_attribute("stage_version")),
          read_string_attribute("key")};
}

bool Hdf5Reader::has(const std::string& path) const {
  return H5Lexists(file_, path.c_str(), H5P_DEFAULT) > 0;
}

std::vector<std::uint64_t> Hdf5Reader::shape(const std::string& path) const {
  Handle set(checked(H5Dopen2(file_, path.c_str(), H5P_DEFAULT), name_ + ": no dataset " + path),
             H5Dclose);
  Handle space(H5Dget_space(set.get()), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  std::vector<hsize_t> dims(static_cast<size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return {dims.begin(), dims.end()};
}

namespace {

template <typename T>
std::vector<T> read_numbers(hid_t file, const std::string& name, const std::string& path,
                            hid_t type) {
  Handle set(checked(H5Dopen2(file, path.c_str(), H5P_DEFAULT), name + ": no dataset " + path),
             H5Dclose);
  Handle space(H5Dget_space(set.get()), H5Sclose);
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  std::vector<T> values(static_cast<size_t>(count));
  check(H5Dread(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
        name + ": read " + path);
  return values;
}

}  // namespace

std::vector<double> Hdf5Reader::read_doubles(const std::string& path) const {
  return read_numbers<double>(file_, name_, path, H5T_NATIVE_DOUBLE);
}

std::vector<std::int32_t> Hdf5Reader::read_ints(const std::string& path) const {
  return read_numbers<std::int32_t>(file_, name_, path, H5T_NATIVE_INT32);
}

std::vector<std::string> Hdf5Reader::read_strings(const std::string& path) const {
  Handle set(checked(H5Dopen2(file_, path.c_str(), H5P_DEFAULT), name_ + ": no dataset " + path),
             H5Dclose);
  Handle space(H5Dget_space(set.get()), H5Sclose);
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  Handle type(string_type(), H5Tclose);
  std::vector<char*> pointers(static_cast<size_t>(count), nullptr);
  check(H5Dread(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()),
        name_ + ": read " + path);
  std::vector<std::string> values;
  for (char* p : pointers) values.emplace_back(p ? p : "");
  H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, pointers.data());
  return values;
}

double Hdf5Reader::read_double_attribute(const std::string& name) const {
  Handle attribute(checked(H5Aopen(file_, name.c_str(), H5P_DEFAULT),
                           name_ + ": no attribute " + name),
                   H5Aclose);
  double value = 0;
  check(H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, &value), name_ + ": attribute " + name);
  return value;
}

std::string Hdf5Reader::read_string_attribute(const std::string& name) const {
  Handle attribute(checked(H5Aopen(file_, name.c_str(), H5P_DEFAULT),
                           name_ + ": no attribute " + name),
                   H5Aclose);
  Handle type(string_type(), H5Tclose);
  char* text = nullptr;
  check(H5Aread(attribute.get(), type.get(), &text), name_ + ": attribute " + name);
  std::string value = text ? text : "";
  H5free_memory(text);
  return value;
}

}  // namespace ppipe::store
