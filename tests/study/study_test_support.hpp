#pragma once
// A tiny study for the study tests: 30 particles of the paper scene, a short settle, three
// friction values and a Hooke/Hertz pair whose Hooke run is a duplicate of mu_0.5.
#include <string>

namespace granmix::studytest {

inline const char* kTinyStudy = R"(
[study]
name = "tiny"
set = { "particles.count" = 30, "time.duration" = 0.04, "output.snapshot_interval" = 0.02, "analysis.window" = [0.0, 100.0] }

[settle]
set = { "time.settle" = 0.02 }

[[sweep]]
name = "mu"
vary = { "material.friction" = [0.2, 0.5, 1.0] }

[[sweep]]
name = "law"
vary = { "contact.normal" = ["hooke", "hertz"], "material.friction" = [0.5] }

[[figure]]
name = "pi_mu"
kind = "pi"
runs = ["mu_0.2", "mu_1.0"]

[[figure]]
name = "Y_mu"
kind = "Y"
runs = ["mu_0.2", "mu_1.0"]
columns = ["small", "large"]

[[figure]]
name = "fit_mu"
kind = "fit"
runs = ["mu_0.2", "mu_0.5", "mu_1.0"]
x = "material.friction"

[[figure]]
name = "table_law"
kind = "table"
runs = ["law_hooke_0.5", "law_hertz_0.5"]
rows = "material.friction"
columns = "contact.normal"

[[figure]]
name = "view"
kind = "particles"
runs = ["mu_0.5"]
times = [0.0, 0.04]
)";

}  // namespace granmix::studytest
