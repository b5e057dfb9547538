#include <io/xdmf.hpp>

#include <io/io_error.hpp>
#include <io/layout.hpp>

#include <algorithm>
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
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void data_item(std::ostream& out, const std::string& dims, const char* number_type, const std::string& ref) {
  out << "          <DataItem Dimensions=\"" << dims << "\" NumberType=\"" << number_type
      << "\" Precision=\"8\" Format=\"HDF\">" << ref << "</DataItem>\n";
}

void attribute(std::ostream& out, const char* name, const char* kind, const std::string& dims, const char* number_type,
               const std::string& ref) {
  out << "        <Attribute Name=\"" << name << "\" AttributeType=\"" << kind << "\" Center=\"Node\">\n";
  data_item(out, dims, number_type, ref);
  out << "        </Attribute>\n";
}

//! The 8 corners of a box in VTK hexahedron order: the lower z face counter-clockwise seen
//! from +z, then the upper one.
std::string corners(const AlignedBox& b) {
  std::ostringstream out;
  out.precision(17);
  const double xs[4] = {b.lo[0], b.hi[0], b.hi[0], b.lo[0]};
  const double ys[4] = {b.lo[1], b.lo[1], b.hi[1], b.hi[1]};
  for (int face = 0; face < 2; ++face)
    for (int k = 0; k < 4; ++k)
      out << (face || k ? " " : "") << xs[k] << " " << ys[k] << " " << (face ? b.hi[2] : b.lo[2]);
  return out.str();
}

//! One grid per snapshot that records the box `which` selects; nothing when none does.
void box_collection(std::ostream& out, const char* name, const std::vector<XdmfSnapshot>& snapshots,
                    const std::optional<AlignedBox> XdmfSnapshot::*which, bool edges) {
  if (std::none_of(snapshots.begin(), snapshots.end(),
                   [which](const XdmfSnapshot& s) { return (s.*which).has_value(); }))
    return;
  // The box's 12 edges: the lower face, the upper face, the 4 uprights.
  const char* edge_list = "0 1 1 2 2 3 3 0 4 5 5 6 6 7 7 4 0 4 1 5 2 6 3 7";
  out << "    <Grid Name=\"" << name << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const XdmfSnapshot& s : snapshots) {
    if (!(s.*which)) continue;
    out << "      <Grid Name=\"" << name << "_" << layout::snapshot_name(s.index) << "\" GridType=\"Uniform\">\n"
        << "        <Time Value=\"" << s.t << "\"/>\n";
    if (edges)
      out << "        <Topology TopologyType=\"Polyline\" NumberOfElements=\"12\" NodesPerElement=\"2\">\n"
          << "          <DataItem Dimensions=\"12 2\" NumberType=\"Int\" Format=\"XML\">" << edge_list
          << "</DataItem>\n";
    else
      out << "        <Topology TopologyType=\"Hexahedron\" NumberOfElements=\"1\">\n"
          << "          <DataItem Dimensions=\"1 8\" NumberType=\"Int\" Format=\"XML\">0 1 2 3 4 5 6 7</DataItem>\n";
    out << "        </Topology>\n"
        << "        <Geometry GeometryType=\"XYZ\">\n"
        << "          <DataItem Dimensions=\"8 3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">"
        << corners(*(s.*which)) << "</DataItem>\n"
        << "        </Geometry>\n"
        << "      </Grid>\n";
  }
  out << "    </Grid>\n";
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
  out << "    </Grid>\n";
  box_collection(out, "box", snapshots, &XdmfSnapshot::box, true);
  box_collection(out, "bar", snapshots, &XdmfSnapshot::bar, false);
  out << "  </Domain>\n"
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
