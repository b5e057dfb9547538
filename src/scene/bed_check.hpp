#pragma once
//! The checks every bed a run starts from passes, whoever made it: a CSV bed
//! (particles.file), the last snapshot of an output file (--initial), a checkpoint's particles
//! (--initial-checkpoint), a generated bed (its masses).
#include "scene.hpp"

#include <granmix/particles.hpp>

namespace granmix {

//! Where a particle centre may not start.
struct CentreProblem {
  enum Kind { none, outside_box, beyond_wall, inside_bar };
  Kind kind = none;
  int where = -1;  //!< outside_box: the axis; beyond_wall: the wall (kWallNames)
};

//! The first problem of centre c (3 values) in scene s: outside the domain box on an axis
//! (whole_box: every face counts) or beyond one of its walls (otherwise: only the faces that
//! are walls), then inside the stirrer bar at its start position (open faces excluded).
CentreProblem check_centre(const Scene& s, const double* c, bool whole_box);

//! The engine needs masses and moments of inertia > 0: an absurd density or radius can
//! underflow them (or overflow to inf). Throws InputError naming material.density.
void check_bed_masses(const HostParticles& p, const Scene& s);

}  // namespace granmix
