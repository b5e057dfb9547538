#pragma once
//! XDMF sidecar so ParaView (or VisIt) opens the snapshots of a granmix .h5 file. The Domain
//! holds up to three temporal collections, one grid per snapshot each, at the snapshot's time:
//!   "particles"  Polyvertex grids whose heavy data point into the .h5 by file name (x as the
//!                geometry; radius, velocity, w, id as node attributes)
//!   "box"        the domain box as its 12 edges (a Polyline grid of 12 two-node segments, so
//!                that ParaView draws it as a wire frame around the bed), from the snapshot's
//!                box_lo, box_hi
//!   "bar"        the stirrer bar as one Hexahedron where the snapshot records it (bar_lo,
//!                bar_hi), so that stepping through time shows the bar where it stood
//! The box and bar geometry is written into the XML itself (8 corners each). A collection is
//! left out when no snapshot records its box (files written before they were recorded, scenes
//! without a stirrer); a snapshot that does not record it has no grid in that collection.
#include <io/aligned_box.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace granmix {

struct XdmfSnapshot {
  std::size_t index = 0;  //!< NNNNNN of /snapshots/NNNNNN
  double t = 0;
  std::size_t particles = 0;
  std::optional<AlignedBox> box, bar;  //!< as the snapshot records them
};

//! `<stem>.xdmf` next to `<stem>.h5` (the extension of h5_path is replaced, or appended).
std::string xdmf_path_for(const std::string& h5_path);

//! The XDMF document; h5_file_name is written as given (a bare name keeps the pair movable).
std::string xdmf_document(const std::string& h5_file_name, const std::vector<XdmfSnapshot>& snapshots);

//! Writes the document for h5_path next to it, replacing the old one atomically (a reader
//! never sees a half-written sidecar). Throws IoError naming the sidecar.
void write_xdmf(const std::string& h5_path, const std::vector<XdmfSnapshot>& snapshots);

}  // namespace granmix
