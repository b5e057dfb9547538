#pragma once
//! Internal: one snapshot group in /snapshots, shared by the writer and the reader.
#include <io/h5_util.hpp>
#include <io/snapshot.hpp>
#include <io/xdmf.hpp>

namespace granmix::h5 {

//! Writes /snapshots/NNNNNN. The group is built anonymously and linked in only when
//! complete, so the file never shows a snapshot with missing datasets.
void write_snapshot_group(hid_t snapshots, std::size_t index, const Snapshot& snap, const std::string& path);

//! Reads and checks (shapes, types) /snapshots/NNNNNN.
Snapshot read_snapshot_group(hid_t snapshots, std::size_t index, const std::string& path);

//! Snapshot indices in the group, increasing (links that are not NNNNNN are ignored).
std::vector<std::size_t> snapshot_indices(hid_t snapshots, const std::string& path);

//! Index, time and particle count of every snapshot, for the XDMF sidecar.
std::vector<XdmfSnapshot> list_snapshots(hid_t snapshots, const std::string& path);

}  // namespace granmix::h5
