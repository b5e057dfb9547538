// The /summary group (see summary.hpp).
#include <io/summary.hpp>

#include <io/h5_util.hpp>
#include <io/layout.hpp>

#include <limits>
#include <type_traits>

namespace granmix {

namespace h5 {

void write_summary_attributes(hid_t file, const SummaryAttributes& attributes, const std::string& path) {
  Handle group = link_exists(file, layout::kSummary)
                     ? open_group(file, layout::kSummary, path)
                     : Handle(check(H5Gcreate2(file, layout::kSummary, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), path,
                                    "cannot create /summary in"),
                              H5Gclose);
  for (const SummaryAttribute& a : attributes) {
    std::visit(
        [&](const auto& value) {
          using T = std::decay_t<decltype(value)>;
          if constexpr (std::is_same_v<T, double>)
            write_double_attribute(group.get(), a.name, value, path);
          else if constexpr (std::is_same_v<T, long long>)
            write_int_attribute(group.get(), a.name, value, path);
          else if constexpr (std::is_same_v<T, std::string>)
            write_string_attribute(group.get(), a.name, value, path);
          else
            write_double_array_attribute(group.get(), a.name, value.data(), value.size(), path);
        },
        a.value);
  }
}

}  // namespace h5

void write_summary(const std::string& path, const SummaryAttributes& attributes) {
  h5::QuietErrors quiet;
  h5::Handle file = h5::open_file(path, H5F_ACC_RDWR);
  h5::write_summary_attributes(file.get(), attributes, path);
  h5::check_status(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), path, "cannot flush");
  if (file.reset() < 0) h5::fail(path, "cannot close");
}

std::optional<std::vector<double>> read_summary(const std::string& path, const std::vector<std::string>& required,
                                                const std::vector<std::string>& optional) {
  try {
    h5::QuietErrors quiet;
    h5::Handle file = h5::open_file(path, H5F_ACC_RDONLY);
    if (!h5::link_exists(file.get(), layout::kSummary)) return std::nullopt;
    h5::Handle g = h5::open_group(file.get(), layout::kSummary, path);
    if (!required.empty() && !h5::attribute_exists(g.get(), required.front())) return std::nullopt;
    const std::string where = std::string("/") + layout::kSummary;
    std::vector<double> values;
    for (const std::string& name : required) values.push_back(h5::read_double_attribute(g.get(), name, path, where));
    for (const std::string& name : optional)
      values.push_back(h5::attribute_exists(g.get(), name) ? h5::read_double_attribute(g.get(), name, path, where)
                                                           : std::numeric_limits<double>::quiet_NaN());
    return values;
  } catch (const IoError&) {
    return std::nullopt;
  }
}

std::optional<std::vector<double>> read_summary_array(const std::string& path, const std::string& name) {
  try {
    h5::QuietErrors quiet;
    h5::Handle file = h5::open_file(path, H5F_ACC_RDONLY);
    if (!h5::link_exists(file.get(), layout::kSummary)) return std::nullopt;
    h5::Handle g = h5::open_group(file.get(), layout::kSummary, path);
    if (!h5::attribute_exists(g.get(), name)) return std::nullopt;
    h5::Handle attr(H5Aopen(g.get(), name.c_str(), H5P_DEFAULT), H5Aclose);
    if (attr.get() < 0) return std::nullopt;
    h5::Handle space(H5Aget_space(attr.get()), H5Sclose);
    h5::Handle type(H5Aget_type(attr.get()), H5Tclose);
    if (space.get() < 0 || type.get() < 0 || H5Tget_class(type.get()) != H5T_FLOAT) return std::nullopt;
    const hssize_t n = H5Sget_simple_extent_npoints(space.get());
    if (n < 0) return std::nullopt;
    std::vector<double> values(static_cast<std::size_t>(n));
    if (n > 0 && H5Aread(attr.get(), H5T_NATIVE_DOUBLE, values.data()) < 0) return std::nullopt;
    return values;
  } catch (const IoError&) {
    return std::nullopt;
  }
}

}  // namespace granmix
