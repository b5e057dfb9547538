#include <io/xdmf.hpp>

#include <io/io_error.hpp>
#include <io/layout.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

namespace granmix {

namespace {

std::string xml_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

void data_item(std::ostream& out, const std::string& dims, const char* number_type, const std::string& ref) {
  out << "          <DataItem Dimensions=\"" << dims << "\" NumberType=\"" << number_type
      << "\" Precision=\"8\" Format=\"HDF\">" << ref << "</DataItem>\n";
}

void attribute(std::ostream& out, const char* name, const char* kind, const std::string& dims,
               const char* number_type, const std::string& ref) {
  out << "        <Attribute Name=\"" << name << "\" AttributeType=\"" << kind << "\" Center=\"Node\">\n";
  data_item(out, dims, number_type, ref);
  out << "        </Attribute>\n";
}

}  // namespace

std::string xdmf_path_for(const std::string& h5_path) {
  return std::filesystem::path(h5_path).replace_extension(".xdmf").string();
}

std::string xdmf_document(const std::string& h5_file_name, const std::vector<XdmfSnapshot>& snapshots) {
  std::ostringstream out;
  out.precision(17);  // times round-trip exactly
  const std::string file = xml_escape(h5_file_name);
  out << "<?xml version=\"1.0\" ?>\n"
      << "<Xdmf Version=\"3.0\">\n"
      << "  <Domain>\n"
      << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const XdmfSnapshot& s : snapshots) {
    const std::string name = layout::snapshot_name(s.index);
    const std::string ref = file + ":" + layout::snapshot_path(s.index) + "/";
    const std::string n = std::to_string(s.particles);
    const std::string n3 = n + " 3";
    out << "      <Grid Name=\"" << name << "\" GridType=\"Uniform\">\n"
        << "        <Time Value=\"" << s.t << "\"/>\n"
        << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\"/>\n"
        << "        <Geometry GeometryType=\"XYZ\">\n";
    data_item(out, n3, "Float", ref + "x");
    out << "        </Geometry>\n";
    attribute(out, "radius", "Scalar", n, "Float", ref + "r");
    attribute(out, "velocity", "Vector", n3, "Float", ref + "v");
    attribute(out, "w", "Vector", n3, "Float", ref + "w");
    attribute(out, "id", "Scalar", n, "Int", ref + "id");
    out << "      </Grid>\n";
  }
  out << "    </Grid>\n"
      << "  </Domain>\n"
      << "</Xdmf>\n";
  return out.str();
}

void write_xdmf(const std::string& h5_path, const std::vector<XdmfSnapshot>& snapshots) {
  const std::string path = xdmf_path_for(h5_path);
  const std::string tmp = path + ".tmp";
  const std::string text = xdmf_document(std::filesystem::path(h5_path).filename().string(), snapshots);
  auto fail = [&](const std::string& what) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw IoError(path, "cannot " + what + " XDMF sidecar '" + path + "': " + std::strerror(err));
  };
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) fail("create");
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const int write_errno = errno;
  if (std::fclose(f) != 0 || !written) {
    if (!written) errno = write_errno;
    fail("write");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("replace");
}

}  // namespace granmix
