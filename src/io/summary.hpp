#pragma once
//! The /summary group of an output file: named scalar and short array attributes that sum a
//! run up (its P_B from /timeseries, the P_B recomputed from the snapshots, the P_B without the
//! stroke ends; README.md, "Layout of the output file", lists them). Every writer of /summary
//! goes through write_summary, every reader through read_summary, so the group has one format.
#include <hdf5.h>

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace granmix {

//! One /summary attribute: a float64 scalar, a 1-D float64 array, an int64 scalar or a string.
struct SummaryAttribute {
  std::string name;
  std::variant<double, std::vector<double>, long long, std::string> value;
};
using SummaryAttributes = std::vector<SummaryAttribute>;

//! Writes the attributes, in order, into /summary of path (created when absent), replacing
//! those of the same names and leaving the others alone. Throws IoError.
void write_summary(const std::string& path, const SummaryAttributes& attributes);

//! The scalar attributes `required` of /summary, then `optional` (NaN where absent). Nothing
//! when the file or /summary cannot be read, a required attribute is absent, or a value is
//! not a number.
std::optional<std::vector<double>> read_summary(const std::string& path, const std::vector<std::string>& required,
                                                const std::vector<std::string>& optional = {});

//! A 1-D float64 attribute of /summary, whatever its length (a scalar: one value); nothing
//! when the file, /summary or the attribute cannot be read.
std::optional<std::vector<double>> read_summary_array(const std::string& path, const std::string& name);

namespace h5 {
//! write_summary into a file already open for writing (no flush).
void write_summary_attributes(hid_t file, const SummaryAttributes& attributes, const std::string& path);
}  // namespace h5

}  // namespace granmix
