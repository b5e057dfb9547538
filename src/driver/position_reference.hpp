#pragma once
//! The reference state of the Doucet_position column (analysis/doucet.hpp): the particles'
//! positions at the run's t = 0 (the settled bed, or the state a run from --initial or
//! --initial-checkpoint starts its clock at). A run takes it at its t = 0 row, writes it into
//! every checkpoint (/t0_positions, io/checkpoint.hpp) and a restart carries it on, so the
//! column continues bitwise as in a run never stopped.
//!
//! A checkpoint without it (an older granmix's): the reference is taken from the run's output,
//! its snapshot 000000, when that snapshot is at t = 0 and holds the checkpoint's particles:
//! the same doubles the run held (a snapshot stores positions exactly, by id). Otherwise
//! (no such file, a snapshot 000000 of a later time, e.g. an output a restart with -o began)
//! the run goes on without it and Doucet_position reads NaN.
#include <analysis/doucet.hpp>
#include <io/checkpoint.hpp>
#include <io/snapshot.hpp>

#include <optional>
#include <string>

namespace granmix {

//! The reference of a state (its snapshot at t = 0).
analysis::PositionReference position_reference(const Snapshot& t0);

//! The reference a restart continues with: the checkpoint's, else that of `output` (the run's own
//! output) as above; nothing where neither has one, with the reason in why.
std::optional<analysis::PositionReference> restart_position_reference(const Checkpoint& checkpoint,
                                                                      const std::string& output, std::string* why);

//! The checkpoint's members that hold a reference.
void store_position_reference(const analysis::PositionReference& reference, Checkpoint& checkpoint);

}  // namespace granmix
