#pragma once
//! Continuing an output file from a checkpoint (`granmix run --restart` without -o): what an
//! interrupted run wrote after its checkpoint is cut off, so that the restart writes those rows
//! and snapshots again and none is duplicated.
#include <cstdint>
#include <string>
#include <vector>

namespace granmix {

//! Prepares the output a checkpoint belongs to for OutputFile::append: checks that it holds at
//! least `rows` time-series rows, that row rows-1 holds `last_row` (bitwise, per column name:
//! the output is the checkpoint's own run, not another with the same schedule) and that
//! snapshots 0 .. snapshots-1 exist; then cuts /timeseries back to `rows` rows and deletes the snapshots
//! with index >= `snapshots` (what an interrupted run wrote after its checkpoint; the restart
//! writes those rows and snapshots again, so nothing is duplicated), replaces the root
//! `scene` attribute with `scene` (the restart's scene: its time.duration may differ) and
//! deletes /summary (the results of an earlier end; the restart writes its own at its end).
//! Throws IoError with the reason.
void truncate_output_for_restart(const std::string& path, std::int64_t rows, std::int64_t snapshots,
                                 const std::vector<std::string>& columns, const std::vector<double>& last_row,
                                 const std::string& scene);

}  // namespace granmix
