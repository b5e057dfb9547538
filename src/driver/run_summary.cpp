// The end-of-run report (see run_summary.hpp).
#include "driver/run_summary.hpp"

#include "driver/progress.hpp"

#include <iomanip>

namespace granmix {

void print_summary(std::ostream& out, const RunSummary& s) {
  const std::int64_t steps = s.settle_steps + s.steps;
  const double rate = s.stepping_seconds > 0 ? static_cast<double>(steps) * s.particles / s.stepping_seconds : 0;
  out << "done: " << s.particles << " particles, " << s.settle_steps << " settling + " << s.steps
      << " steps to t = " << s.t_end << " s in " << format_duration(s.wall_seconds) << " ("
      << format_duration(s.stepping_seconds) << " stepping, " << std::setprecision(3) << rate << std::setprecision(6)
      << " particle-steps/s)\n";
  if (s.start_step > 0) out << "  (continued from a checkpoint at step " << s.start_step << ")\n";
  out << "wrote " << s.output << ": " << s.rows << " timeseries rows, " << s.snapshots << " snapshots\n";
  if (s.has_p_b)
    out << "  P_B = " << 100 * s.p_b << " cm/s over analysis.window (from /timeseries; /summary in the file)\n";
  if (!s.checkpoint.empty())
    out << "  checkpoint: " << s.checkpoint << " (continue: granmix run --restart " << s.checkpoint
        << " --set time.duration=T)\n";
  std::string xdmf = s.output;
  const auto slash = xdmf.find_last_of('/');
  const auto dot = xdmf.find_last_of('.');
  xdmf =
      (dot != std::string::npos && (slash == std::string::npos || dot > slash) ? xdmf.substr(0, dot) : xdmf) + ".xdmf";
  out << "  read it:  python3 -c \"import h5py; f = h5py.File('" << s.output
      << "', 'r'); print(list(f['timeseries']), f['timeseries/kinetic_energy'][-1])\"\n";
  out << "  view it:  open " << xdmf << " in ParaView\n";
}

}  // namespace granmix
