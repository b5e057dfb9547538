// The /analysis group (see analysis_series.hpp).
#include <io/analysis_series.hpp>

#include <io/h5_util.hpp>
#include <io/layout.hpp>

namespace granmix {

void write_analysis_series(const std::string& path, const std::vector<SeriesColumn>& columns,
                           const SummaryAttributes& summary) {
  h5::QuietErrors quiet;
  h5::Handle file = h5::open_file(path, H5F_ACC_RDWR);
  if (h5::link_exists(file.get(), layout::kAnalysis))
    h5::check_status(H5Ldelete(file.get(), layout::kAnalysis, H5P_DEFAULT), path, "cannot replace /analysis in");
  {
    h5::Handle group(h5::check(H5Gcreate2(file.get(), layout::kAnalysis, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), path,
                               "cannot create /analysis in"),
                     H5Gclose);
    for (const SeriesColumn& c : columns) {
      h5::write_dataset(group.get(), c.name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {c.values->size()}, c.values->data(),
                        path);
      h5::Handle dset = h5::open_dataset(group.get(), c.name, path);
      h5::write_string_attribute(dset.get(), "units", c.units, path);
    }
  }
  h5::write_summary_attributes(file.get(), summary, path);
  h5::check_status(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), path, "cannot flush");
  if (file.reset() < 0) h5::fail(path, "cannot close");
}

}  // namespace granmix
