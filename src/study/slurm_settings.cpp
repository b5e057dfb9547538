// Site settings of the Slurm script (see slurm_settings.hpp).
#include "study/slurm_settings.hpp"

#include <scene/input_error.hpp>

#include <regex>

namespace granmix::study {

const char* slurm_setting_keys() { return "time, memory, partition, account, signal, setup"; }

void set_slurm_setting(SlurmSettings& settings, const std::string& key, const std::string& value,
                       const std::string& where, const std::string& origin) {
  const auto fail = [&](const std::string& why) {
    throw InputError(where, "study error: " + where + " = \"" + value + "\": " + why + " (" + origin + ")");
  };
  // Values go into #SBATCH lines and shell words: no spaces, quotes or other shell syntax.
  static const std::regex plain_word(R"([A-Za-z0-9_.,:+=@%-]+)");
  if (key == "time") {
    static const std::regex slurm_time(
        R"([0-9]+|[0-9]+:[0-9]{2}|[0-9]+:[0-9]{2}:[0-9]{2}|[0-9]+-[0-9]+(:[0-9]{2}){0,2})");
    if (!std::regex_match(value, slurm_time))
      fail("must be a Slurm time limit: MINUTES, MM:SS, HH:MM:SS, D-HH, D-HH:MM or D-HH:MM:SS (e.g. \"02:00:00\")");
    settings.time = value;
  } else if (key == "memory") {
    static const std::regex slurm_memory(R"([0-9]+[KMGTkmgt]?)");
    if (!std::regex_match(value, slurm_memory))
      fail("must be a Slurm memory size: a whole number with K, M, G or T (e.g. \"4G\")");
    settings.memory = value;
  } else if (key == "partition" || key == "account") {
    if (!std::regex_match(value, plain_word))
      fail("must be one word of letters, digits and _ . , - (no spaces or quotes)");
    (key == "partition" ? settings.partition : settings.account) = value;
  } else if (key == "signal") {
    static const std::regex seconds(R"([0-9]{1,5})");
    if (!std::regex_match(value, seconds) || std::stoi(value) < 1 || std::stoi(value) > 65535)
      fail("must be a whole number of seconds in [1, 65535] (how long before the time limit Slurm sends SIGTERM)");
    settings.signal_seconds = std::stoi(value);
  } else if (key == "setup") {
    if (value.empty() || value.find('\n') != std::string::npos)
      fail("must be one non-empty shell line (one entry per line)");
    settings.setup.push_back(value);
  } else {
    throw InputError(where, "study error: " + where + ": unknown Slurm setting (allowed: " +
                                std::string(slurm_setting_keys()) + ") (" + origin + ")");
  }
}

void set_slurm_setting_text(SlurmSettings& settings, const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--slurm", "study error: --slurm '" + text + "': expected KEY=VALUE with KEY one of " +
                                    std::string(slurm_setting_keys()) + " (e.g. --slurm time=02:00:00)");
  const std::string key = text.substr(0, eq);
  set_slurm_setting(settings, key, text.substr(eq + 1), "--slurm " + key, "on the command line");
}

}  // namespace granmix::study
