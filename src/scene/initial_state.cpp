// What `granmix run --initial FILE` starts from (see initial_state.hpp).
#include "scene/initial_state.hpp"

#include "scene/bed_check.hpp"
#include "scene/input_error.hpp"

#include <io/checkpoint.hpp>
#include <io/io_error.hpp>
#include <io/reader.hpp>
#include <io/snapshot.hpp>

#include <cmath>

namespace granmix {

namespace {

//! The checks of a bed read from a file (the snapshot's rows, or a checkpoint's particles as
//! a snapshot): InputError naming --initial, the file and the row.
void check_initial_rows(const Snapshot& snap, const Scene& s, const std::string& key, const std::string& path,
                        const char* what) {
  auto bad = [&](std::size_t row, const std::string& why) {
    return InputError(key, key + " " + path + ": " + what + ", row " + std::to_string(row) + ": " + why);
  };
  if (snap.size() == 0) throw InputError(key, key + " " + path + ": the " + what + " has no particles");
  for (std::size_t i = 0; i < snap.size(); ++i) {
    for (std::size_t k = 0; k < 3; ++k)
      if (!std::isfinite(snap.x[3 * i + k]) || !std::isfinite(snap.v[3 * i + k]) || !std::isfinite(snap.w[3 * i + k]))
        throw bad(i, "non-finite position or velocity");
    if (!(snap.r[i] > 0) || !std::isfinite(snap.r[i])) throw bad(i, "radius must be > 0");
    if (i > 0 && snap.id[i] <= snap.id[i - 1]) throw bad(i, "ids are not unique and increasing");
    const CentreProblem where = check_centre(s, &snap.x[3 * i], false);
    if (where.kind == CentreProblem::beyond_wall)
      throw bad(i, std::string("centre beyond the wall ") + kWallNames[static_cast<std::size_t>(where.where)]);
    if (where.kind == CentreProblem::inside_bar) throw bad(i, "centre inside the stirrer bar at rest");
  }
}

}  // namespace

HostParticles read_initial_bed(const std::string& path, const Scene& s) {
  Snapshot snap;
  try {
    snap = read_last_snapshot(path);
  } catch (const IoError& e) {
    const char* hint =
        is_checkpoint_file(path) ? " (it is a checkpoint: --initial-checkpoint starts from its state)" : "";
    throw InputError("--initial", std::string("--initial: ") + e.what() + hint);
  }
  check_initial_rows(snap, s, "--initial", path, "last snapshot");
  auto store = make_store(snap);
  set_sphere_properties(store, s.material.density);
  return store;
}

InitialState read_initial_checkpoint(const std::string& path, const Scene& s) {
  const std::string key = "--initial-checkpoint";
  Checkpoint c;
  try {
    c = read_checkpoint(path);
  } catch (const IoError& e) {
    throw InputError(key, key + ": " + e.what());
  }
  check_initial_rows(make_snapshot(c.time(), c.particles), s, key, path, "checkpoint's particles (in id order)");
  InitialState state;
  try {
    state.scene = parse_scene(c.scene, {}, path + ":/scene");
  } catch (const InputError& e) {
    throw InputError(key, key + " " + path + ": the checkpoint's scene: " + e.what());
  }
  state.particles = std::move(c.particles);
  set_sphere_properties(state.particles, s.material.density);
  state.history = std::move(c.history);
  state.extent = c.extent;
  return state;
}

std::vector<std::string> resettle_keys(const Scene& bed, const Scene& run) {
  std::vector<std::string> keys;
  auto compare = [&keys](bool differs, const char* key) {
    if (differs) keys.emplace_back(key);
  };
  compare(bed.material.density != run.material.density, "material.density");
  compare(bed.gravity != run.gravity, "physics.gravity");
  compare(bed.contact_normal != run.contact_normal, "contact.normal");
  const std::pair<const SurfaceMaterial*, const SurfaceMaterial*> tables[] = {{&bed.material, &run.material},
                                                                              {&bed.wall_material, &run.wall_material}};
  const char* names[] = {"material", "wall_material"};
  for (int k = 0; k < 2; ++k) {
    const SurfaceMaterial& a = *tables[k].first;
    const SurfaceMaterial& b = *tables[k].second;
    const std::string t = names[k];
    if (a.youngs_modulus != b.youngs_modulus) keys.push_back(t + ".youngs_modulus");
    if (a.poisson_ratio != b.poisson_ratio) keys.push_back(t + ".poisson_ratio");
    if (a.shear_modulus != b.shear_modulus) keys.push_back(t + ".shear_modulus");
    if (a.friction != b.friction) keys.push_back(t + ".friction");
  }
  return keys;
}

}  // namespace granmix
