"""What the paper-study scripts share: a setting's members' full outputs, `granmix analyze` on a
copy of one (analyze writes /analysis and /summary into the file it reads; the study's outputs
stay as the runs wrote them), and a relative change with its first-order error."""
import contextlib
import math
import pathlib
import shutil
import subprocess
import tempfile

import h5py
import numpy as np


def member_outputs(study, setting):
    """The full outputs runs/SETTING_mK.h5 of a setting's finished members, by member."""
    return sorted(pathlib.Path(study).glob(f"runs/{setting}_m[0-9].h5"))


@contextlib.contextmanager
def analysed_copy(path, granmix, *options):
    """The output at `path`, copied and analysed by `granmix analyze COPY OPTIONS...`, open for
    reading."""
    with tempfile.TemporaryDirectory() as tmp:
        copy = pathlib.Path(tmp) / "run.h5"
        shutil.copy(path, copy)
        subprocess.run([granmix, "analyze", str(copy), *options], check=True, stdout=subprocess.DEVNULL)
        with h5py.File(copy, "r") as f:
            yield f


def relative_change(a, b, without_error=""):
    """(b - a) / a in % with its first-order error, from two (mean, sem) pairs; `without_error`
    follows the value where a sem is not finite (one member)."""
    r = b[0] / a[0] - 1
    e = (b[0] / a[0]) * math.hypot(a[1] / a[0], b[1] / b[0])
    return f"{100 * r:+.1f} ± {100 * e:.1f} %" if math.isfinite(e) else f"{100 * r:+.1f} %{without_error}"


def mean_sem(values):
    """(mean, standard error of the mean) of the members' values; the error is NaN for one."""
    v = np.array(values, float)
    return v.mean(), (v.std(ddof=1) / math.sqrt(len(v)) if len(v) > 1 else float("nan"))


def show_mean_sem(mean, sem):
    """"m ± s" to 3 decimals, or "m" where the error is NaN."""
    return f"{mean:.3f}" + (f" ± {sem:.3f}" if math.isfinite(sem) else "")
