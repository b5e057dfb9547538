#pragma once
//! The scene file (TOML) as a plain struct, its parser/validator and its writer.
//! Every key, unit, default and range is documented in apps/scenes/README.md; the struct
//! mirrors the file's tables one to one. A parsed Scene is fully resolved: defaults are
//! filled in, so to_toml() writes every key and parse_scene(to_toml(s)) == s.
#include <granmix/normal_law.hpp>
#include "input_error.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace granmix {

enum class Distribution { uniform, uniform_volume };
//! Time integration scheme: Gear's six-value predictor-corrector (the paper's) or velocity Verlet.
enum class IntegratorScheme { gear6, verlet };
//! How a new contact's tangential displacement starts (contact.tangential_start).
enum class TangentialStart { step, touch };

//! Wall names in PlaneWalls slot order: slot k = 2*axis + (0 for "-", 1 for "+").
constexpr std::array<const char*, 6> kWallNames = {"x-", "x+", "y-", "y+", "z-", "z+"};

struct DomainSpec {
  std::array<double, 3> min{0, 0, 0}, max{0, 0, 0};  //!< [m]
  std::array<bool, 6> walls{};                       //!< by PlaneWalls slot
};

//! The stirrer bar: an axis-aligned box spanning the domain's full z extent.
struct StirrerSpec {
  std::array<double, 2> size{0, 0};   //!< x and y extent [m]
  std::array<double, 2> start{0, 0};  //!< lower-left corner (x, y) at t = 0, the leftmost position [m]
  double stroke = 0;                  //!< travel along +x [m]
  double period = 1;                  //!< full back-and-forth period [s]
  //! The drive's force limit [N] (> 0): the bar stands still in a step where the particles push
  //! back along its motion with more (include/granmix/bar_drive.hpp). None ("none", or the key
  //! left out): the rigid drive, along the schedule whatever it costs.
  std::optional<double> max_force;
};

struct ParticlesSpec {
  //! Generated bed (used when file is empty).
  std::int64_t count = 0;
  double radius_min = 0, radius_max = 0;  //!< [m]
  Distribution distribution = Distribution::uniform;
  std::uint64_t seed = 1;
  //! CSV bed; when non-empty the generator fields above are unused and stay at their
  //! defaults. A relative path in a scene file is resolved against that file's folder.
  std::string file;
};

//! The contact material of the walls and the bar (wall_material) or of the particles.
struct SurfaceMaterial {
  double youngs_modulus = 0;      //!< E [Pa]
  double poisson_ratio = 0;       //!< nu
  double shear_modulus = 0;       //!< G [Pa], its own input (the paper's Table 1 is not E / (2 (1 + nu)))
  double damping_normal = 0;      //!< gamma_n [1/s]
  double damping_tangential = 0;  //!< gamma_t [1/s]
  double friction = 0;            //!< mu
};

struct MaterialSpec : SurfaceMaterial {
  double density = 0;  //!< [kg/m^3]
};

struct IntegratorSpec {
  IntegratorScheme scheme = IntegratorScheme::gear6;
  double skin = 1e-3;  //!< Verlet skin [m]
};

//! What the run does with a time step that is large against the contact and Rayleigh times
//! (check_time_step, engine_config.hpp): refuse it (exit 2), only warn, or not check at all.
enum class DtCheck { refuse, warn, off };

//! time.dt_safety when the scene does not give it: the cheapest fraction of the shortest contact
//! time t_c that keeps a binary impact's normal quantities (restitution, contact time, largest
//! overlap) within 1 % and the stirred bed's ensemble observables within their ensemble error
//! of Gear-6 at t_c/50, measured the same for both schemes (perf/RESULTS.md, "Speed against
//! error"): t_c/10 misses the first with either, and the second with Gear-6.
constexpr double kDefaultDtSafety = 1.0 / 15.0;

struct TimeSpec {
  bool dt_auto = true;  //!< dt = "auto": dt = dt_safety * shortest contact time
  double dt = 0;        //!< [s], meaningful when !dt_auto (0 otherwise)
  double dt_safety = kDefaultDtSafety;
  DtCheck dt_check = DtCheck::refuse;
  double duration = 1.0;  //!< simulated time after settling [s]
  double settle = 0.0;    //!< settling time with the bar at rest [s]; 0 = start from the given state
  //! Longest re-settling [s] of a run started from a checkpoint (--initial-checkpoint) whose forces
  //! at rest differ from the checkpoint's scene (initial_state.hpp); 0 = never re-settle.
  double resettle = 0.5;
};

struct OutputSpec {
  std::string file = "granmix.h5";
  double snapshot_interval = 1.0;     //!< [s]
  double timeseries_interval = 0.01;  //!< [s]
  double checkpoint_interval = 10.0;  //!< [s]
};

//! The two size classes of the mixing indices (analysis.mixing_classes): a split at the median
//! radius, or the classes of <Y> (the lowest and the highest fifth of the radius range).
enum class MixingClasses { median, y_classes };
//! What a Lacey sample cell's fraction counts (analysis.lacey_fraction): the particles' volume or their number.
enum class LaceyBasis { volume, count };

//! Ranges of the mixing indices' keys (apps/scenes/README.md, [analysis]), shared by the scene's
//! rules and `granmix analyze`'s options.
constexpr double kMinLaceyCell = 0.5, kMaxLaceyCell = 100;  //!< [largest diameters]
constexpr std::int64_t kMaxLaceyMinCount = 1'000'000;
constexpr std::int64_t kMaxNeighbours = 100;

struct AnalysisSpec {
  double rv = 0.03;                    //!< averaging radius R_V [m]
  std::array<double, 2> window{0, 0};  //!< [t1, t2] for P_B [s]; default [0, duration]
  //! Half-width [s] of the interval around each stroke end left out of the second P_B
  //! (analysis/stroke_ends.hpp); 0 = none. In [0, stirrer.period / 4).
  double exclude_stroke_ends = 0;
  //! [t1, t2] of the plain time mean of Pi(t) in /summary (Pi_mean) [s]; default the window
  //! (the paper's Table 2 text averages Pi(t) itself over [1, 100] s, its equation Pi^2 over [0, 100] s).
  std::array<double, 2> pi_mean_window{0, 0};

  // The mixing indices of the field beside the paper's (each a /timeseries column; off: NaN, not computed).
  MixingClasses mixing_classes = MixingClasses::median;
  bool lacey = true;
  //! Lacey's sample cell edge in largest diameters (2 r_max): about 30 particles per cell in the paper's bed.
  double lacey_cell = 2;
  LaceyBasis lacey_fraction = LaceyBasis::volume;
  std::int64_t lacey_min_count = 5;  //!< cells with fewer particles of the two classes are left out
  bool nearest_neighbour = true;
  std::int64_t neighbours = 12;  //!< k of the nearest-neighbour index
  bool doucet = true;
};

//! The stability guard's limits (apps/scenes/README.md, [guard]); max_speed and energy_jump are
//! off at 0, as EngineConfig's limits are (include/granmix/guard.hpp).
struct GuardSpec {
  double max_overlap = 2.0;    //!< trip above this fraction of the reduced radius
  bool max_speed_auto = true;  //!< max_speed = "auto": kMaxSpeedFactor * characteristic_speed()
  double max_speed = 0;        //!< [m/s] when !max_speed_auto; 0 = off
  double energy_jump =
      1000;  //!< trip when the bed's kinetic energy grows more than this from one row to the next; 0 = off
};

//! Largest ensemble.velocity_perturbation [m/s]: a perturbation, far below the bar's speed.
constexpr double kMaxVelocityPerturbation = 1e-3;

//! One member of an ensemble of runs (apps/scenes/README.md, [ensemble]): the members of a
//! study differ only by `member`, and so by a perturbation of their initial velocities far
//! below any measured quantity, which the bed's chaos grows into independent trajectories.
struct EnsembleSpec {
  //! [m/s]: every velocity component of the run's initial state moves by an amount uniform in
  //! [-p, p]; 0 = none (the initial state as made or read).
  double velocity_perturbation = 0;
  std::uint64_t member = 0;  //!< seed of the perturbation
};

struct Scene {
  DomainSpec domain;
  std::optional<StirrerSpec> stirrer;  //!< no [stirrer] table: no bar
  ParticlesSpec particles;
  MaterialSpec material;
  SurfaceMaterial wall_material;  //!< each key defaults to material's
  NormalLaw contact_normal = NormalLaw::hooke;
  TangentialStart contact_tangential_start = TangentialStart::step;
  IntegratorSpec integrator;
  TimeSpec time;
  std::array<double, 3> gravity{0, -10, 0};  //!< [m/s^2]
  OutputSpec output;
  AnalysisSpec analysis;
  GuardSpec guard;
  EnsembleSpec ensemble;
};

bool operator==(const Scene& a, const Scene& b);
inline bool operator!=(const Scene& a, const Scene& b) { return !(a == b); }

//! Parses and validates a scene. Each override is "table.key=value", value in TOML syntax
//! (a bare word is taken as a string: contact.normal=hertz); overrides are applied to the
//! document before validation. origin names the text in messages (e.g. the file name).
//! Throws InputError on any problem.
Scene parse_scene(const std::string& toml_text, const std::vector<std::string>& overrides = {},
                  const std::string& origin = "<scene>");

//! Reads and parses a scene file; a relative particles.file given in the file (not by an
//! override) is made relative to the file's folder. Throws InputError (also if unreadable).
Scene load_scene_file(const std::string& path, const std::vector<std::string>& overrides = {});

//! The built-in paper scene: apps/scenes/paper.toml, embedded at build time.
Scene default_scene(const std::vector<std::string>& overrides = {});
//! The exact text of apps/scenes/paper.toml as embedded.
std::string_view paper_scene_text();

//! The resolved scene as TOML (every key, full double precision).
std::string to_toml(const Scene& s);

//! Names used in the file, for messages and for the writer.
const char* to_string(NormalLaw law);
const char* to_string(Distribution d);
const char* to_string(IntegratorScheme s);
const char* to_string(TangentialStart t);
const char* to_string(DtCheck c);
const char* to_string(MixingClasses c);
const char* to_string(LaceyBasis b);

//! The scene format's tables and the keys each allows (what parse_scene accepts; a key not in
//! this list is refused with the nearest allowed name), in the format's order.
std::vector<std::pair<std::string, std::vector<std::string>>> scene_keys();

}  // namespace granmix
