#include <io/h5_util.hpp>

#include <cerrno>
#include <cstring>

#include <sys/stat.h>

namespace granmix::h5 {

QuietErrors::QuietErrors() {
  H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

QuietErrors::~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

namespace {

herr_t collect_description(unsigned, const H5E_error2_t* e, void* out) {
  auto* descriptions = static_cast<std::vector<std::string>*>(out);
  if (e->desc == nullptr || e->desc[0] == '\0') return 0;
  std::string text(e->desc);
  // Some descriptions embed ctime() output with its newline; keep the message on one line.
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  descriptions->push_back(text);
  return 0;
}

}  // namespace

std::string take_error_stack() {
  std::vector<std::string> descriptions;  // outermost (the API call) first
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, collect_description, &descriptions);
  H5Eclear2(H5E_DEFAULT);
  if (descriptions.empty()) return "unknown HDF5 error";
  // The outermost entry says what failed, the innermost why (it carries errno and names).
  if (descriptions.size() == 1) return descriptions.front();
  return descriptions.front() + ": " + descriptions.back();
}

void fail(const std::string& path, const std::string& action) { fail_with(path, action, take_error_stack()); }

void fail_with(const std::string& path, const std::string& action, const std::string& reason) {
  throw IoError(path, action + " '" + path + "': " + reason);
}

Handle file_access_list(const std::string& path) {
  Handle fapl(check(H5Pcreate(H5P_FILE_ACCESS), path, "cannot create file access list for"), H5Pclose);
  check_status(H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG), path, "cannot set close degree for");
#if (H5_VERS_MAJOR == 1 && H5_VERS_MINOR == 10 && H5_VERS_RELEASE >= 7) || H5_VERSION_GE(1, 12, 1)
  check_status(H5Pset_file_locking(fapl.get(), false, true), path, "cannot disable file locking for");
#endif  // older HDF5: readers during a run need HDF5_USE_FILE_LOCKING=FALSE
  return fapl;
}

Handle open_file(const std::string& path, unsigned flags) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) fail_with(path, "cannot open", std::strerror(errno));
  if (!S_ISREG(info.st_mode)) fail_with(path, "cannot open", "not a regular file");
  const htri_t is_hdf5 = H5Fis_hdf5(path.c_str());
  if (is_hdf5 < 0) fail(path, "cannot open");
  if (is_hdf5 == 0) fail_with(path, "cannot open", "not an HDF5 file");
  Handle fapl = file_access_list(path);
  // A truncated file fails here, HDF5's reason says "truncated file: eof = ...".
  return Handle(check(H5Fopen(path.c_str(), flags, fapl.get()), path, "cannot open HDF5 file"), H5Fclose);
}

Handle open_group(hid_t loc, const std::string& name, const std::string& path) {
  if (!link_exists(loc, name)) fail_with(path, "missing group " + name + " in", "no such group");
  return Handle(check(H5Gopen2(loc, name.c_str(), H5P_DEFAULT), path, "cannot open group " + name + " in"), H5Gclose);
}

Handle open_dataset(hid_t loc, const std::string& name, const std::string& path) {
  if (!link_exists(loc, name)) fail_with(path, "missing dataset " + name + " in", "no such dataset");
  return Handle(check(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), path, "cannot open dataset " + name + " in"), H5Dclose);
}

bool link_exists(hid_t loc, const std::string& name) {
  // H5Lexists needs every intermediate link to exist, so walk the path one part at a time.
  std::string prefix;
  std::size_t start = 0;
  while (start <= name.size()) {
    std::size_t slash = name.find('/', start);
    if (slash == std::string::npos) slash = name.size();
    const std::string part = name.substr(start, slash - start);
    if (!part.empty()) {
      prefix += (prefix.empty() ? "" : "/") + part;
      if (H5Lexists(loc, prefix.c_str(), H5P_DEFAULT) <= 0) {
        H5Eclear2(H5E_DEFAULT);
        return false;
      }
    }
    start = slash + 1;
  }
  return true;
}

bool attribute_exists(hid_t loc, const std::string& name) {
  const htri_t exists = H5Aexists(loc, name.c_str());
  if (exists < 0) H5Eclear2(H5E_DEFAULT);
  return exists > 0;
}

namespace {

herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->emplace_back(name);
  return 0;
}

}  // namespace

std::vector<std::string> link_names(hid_t group, const std::string& path) {
  std::vector<std::string> names;
  hsize_t idx = 0;
  if (H5Literate(group, H5_INDEX_CRT_ORDER, H5_ITER_INC, &idx, collect_name, &names) >= 0) return names;
  // Groups made without creation-order tracking (by other tools) only iterate by name.
  H5Eclear2(H5E_DEFAULT);
  names.clear();
  idx = 0;
  check_status(H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, &idx, collect_name, &names), path, "cannot list group in");
  return names;
}

std::vector<hsize_t> dataset_dims(hid_t dataset, const std::string& path, const std::string& what) {
  Handle space(check(H5Dget_space(dataset), path, "cannot read the shape of " + what + " in"), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) fail(path, "cannot read the shape of " + what + " in");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0 && H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr) < 0) {
    fail(path, "cannot read the shape of " + what + " in");
  }
  return dims;
}

H5T_class_t dataset_class(hid_t dataset, const std::string& path, const std::string& what) {
  Handle type(check(H5Dget_type(dataset), path, "cannot read the type of " + what + " in"), H5Tclose);
  const H5T_class_t c = H5Tget_class(type.get());
  if (c == H5T_NO_CLASS) fail(path, "cannot read the type of " + what + " in");
  return c;
}

namespace {

Handle scalar_space(const std::string& path) {
  return Handle(check(H5Screate(H5S_SCALAR), path, "cannot create dataspace for"), H5Sclose);
}

//! Creates (replacing any existing one) a scalar attribute and writes one value.
void write_scalar_attribute(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type, const void* value,
                            const std::string& path) {
  const std::string action = "cannot write attribute " + name + " to";
  if (attribute_exists(loc, name)) check_status(H5Adelete(loc, name.c_str()), path, action);
  Handle space = scalar_space(path);
  Handle attr(check(H5Acreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), path, action),
              H5Aclose);
  check_status(H5Awrite(attr.get(), mem_type, value), path, action);
}

Handle open_attribute(hid_t loc, const std::string& name, const std::string& path, const std::string& where) {
  if (!attribute_exists(loc, name))
    fail_with(path, "missing attribute " + name + " on " + where + " in", "no such attribute");
  return Handle(check(H5Aopen(loc, name.c_str(), H5P_DEFAULT), path, "cannot open attribute " + name + " in"),
                H5Aclose);
}

void require_scalar(hid_t attr, const std::string& name, const std::string& path) {
  Handle space(check(H5Aget_space(attr), path, "cannot read attribute " + name + " in"), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) != 1) {
    fail_with(path, "wrong shape of attribute " + name + " in", "expected a single value");
  }
}

}  // namespace

void write_string_attribute(hid_t loc, const std::string& name, const std::string& value, const std::string& path) {
  // Variable-length UTF-8: h5py reads it as str, and the text lives on the global heap, so
  // long values (a whole scene) are not bound by the 64 KiB object-header limit.
  Handle type(check(H5Tcopy(H5T_C_S1), path, "cannot create string type for"), H5Tclose);
  check_status(H5Tset_size(type.get(), H5T_VARIABLE), path, "cannot create string type for");
  check_status(H5Tset_cset(type.get(), H5T_CSET_UTF8), path, "cannot create string type for");
  const char* text = value.c_str();
  write_scalar_attribute(loc, name, type.get(), type.get(), &text, path);
}

void write_double_attribute(hid_t loc, const std::string& name, double value, const std::string& path) {
  write_scalar_attribute(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value, path);
}

void write_int_attribute(hid_t loc, const std::string& name, long long value, const std::string& path) {
  write_scalar_attribute(loc, name, H5T_STD_I64LE, H5T_NATIVE_LLONG, &value, path);
}

std::string read_string_attribute(hid_t loc, const std::string& name, const std::string& path,
                                  const std::string& where) {
  Handle attr = open_attribute(loc, name, path, where);
  require_scalar(attr.get(), name, path);
  const std::string action = "cannot read attribute " + name + " in";
  Handle type(check(H5Aget_type(attr.get()), path, action), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING)
    fail_with(path, "wrong type of attribute " + name + " in", "not a string");
  const htri_t variable = H5Tis_variable_str(type.get());
  check_status(static_cast<herr_t>(variable), path, action);
  if (variable > 0) {
    char* text = nullptr;
    check_status(H5Aread(attr.get(), type.get(), &text), path, action);
    std::string value = text != nullptr ? std::string(text) : std::string();
    H5free_memory(text);
    return value;
  }
  // Fixed-length strings (as written by other tools) may be NUL- or space-padded.
  std::vector<char> buffer(H5Tget_size(type.get()) + 1, '\0');
  check_status(H5Aread(attr.get(), type.get(), buffer.data()), path, action);
  std::string value(buffer.data());
  return value;
}

double read_double_attribute(hid_t loc, const std::string& name, const std::string& path, const std::string& where) {
  Handle attr = open_attribute(loc, name, path, where);
  require_scalar(attr.get(), name, path);
  Handle type(check(H5Aget_type(attr.get()), path, "cannot read attribute " + name + " in"), H5Tclose);
  const H5T_class_t c = H5Tget_class(type.get());
  if (c != H5T_FLOAT && c != H5T_INTEGER) fail_with(path, "wrong type of attribute " + name + " in", "not a number");
  double value = 0;
  check_status(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &value), path, "cannot read attribute " + name + " in");
  return value;
}

void write_double_array_attribute(hid_t loc, const std::string& name, const double* values, std::size_t count,
                                  const std::string& path) {
  const std::string action = "cannot write attribute " + name + " to";
  if (attribute_exists(loc, name)) check_status(H5Adelete(loc, name.c_str()), path, action);
  const hsize_t n = count;
  Handle space(check(H5Screate_simple(1, &n, nullptr), path, action), H5Sclose);
  Handle attr(check(H5Acreate2(loc, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), path, action),
              H5Aclose);
  check_status(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, values), path, action);
}

std::vector<double> read_double_array_attribute(hid_t loc, const std::string& name, std::size_t count,
                                                const std::string& path, const std::string& where) {
  Handle attr = open_attribute(loc, name, path, where);
  Handle space(check(H5Aget_space(attr.get()), path, "cannot read attribute " + name + " in"), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) != static_cast<hssize_t>(count))
    fail_with(path, "wrong shape of attribute " + name + " on " + where + " in",
              "expected " + std::to_string(count) + " values");
  Handle type(check(H5Aget_type(attr.get()), path, "cannot read attribute " + name + " in"), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_FLOAT) fail_with(path, "wrong type of attribute " + name + " in", "not floats");
  std::vector<double> values(count);
  check_status(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, values.data()), path, "cannot read attribute " + name + " in");
  return values;
}

long long read_int_attribute(hid_t loc, const std::string& name, const std::string& path, const std::string& where) {
  Handle attr = open_attribute(loc, name, path, where);
  require_scalar(attr.get(), name, path);
  Handle type(check(H5Aget_type(attr.get()), path, "cannot read attribute " + name + " in"), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_INTEGER)
    fail_with(path, "wrong type of attribute " + name + " in", "not an integer");
  long long value = 0;
  check_status(H5Aread(attr.get(), H5T_NATIVE_LLONG, &value), path, "cannot read attribute " + name + " in");
  return value;
}

void write_dataset(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type,
                   const std::vector<hsize_t>& dims, const void* data, const std::string& path) {
  const std::string action = "cannot write dataset " + name + " to";
  Handle space(check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), path, action), H5Sclose);
  Handle dset(
      check(H5Dcreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), path, action),
      H5Dclose);
  hsize_t elements = 1;
  for (hsize_t d : dims) elements *= d;
  if (elements == 0) return;  // an empty vector's data() may be null, which H5Dwrite rejects
  check_status(H5Dwrite(dset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), path, action);
}

}  // namespace granmix::h5
