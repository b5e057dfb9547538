#pragma once
//! XDMF sidecar so ParaView (or VisIt) opens the particle snapshots of a granmix .h5 file: a
//! temporal collection of Polyvertex grids whose heavy data point into the .h5 by file name.
#include <cstddef>
#include <string>
#include <vector>

namespace granmix {

struct XdmfSnapshot {
  std::size_t index = 0;  //!< NNNNNN of /snapshots/NNNNNN
  double t = 0;
  std::size_t particles = 0;
};

//! `<stem>.xdmf` next to `<stem>.h5` (the extension of h5_path is replaced, or appended).
std::string xdmf_path_for(const std::string& h5_path);

//! The XDMF document; h5_file_name is written as given (a bare name keeps the pair movable).
std::string xdmf_document(const std::string& h5_file_name, const std::vector<XdmfSnapshot>& snapshots);

//! Writes the document for h5_path next to it, replacing the old one atomically (a reader
//! never sees a half-written sidecar). Throws IoError naming the sidecar.
void write_xdmf(const std::string& h5_path, const std::vector<XdmfSnapshot>& snapshots);

}  // namespace granmix
