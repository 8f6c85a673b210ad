"""What dipole's magnetometer and Basilisk's magnetometer module produce for the same numbers.

Run by bench/mag_vs_basilisk.sh (which builds dipole-mag-samples and the venv with bsk):
    python mag_vs_basilisk.py DIPOLE_MAG_SAMPLES [N]

For each setting, both sensors are read N times on a constant field with the body and sensor
frames aligned. Statistics are of the error e = m - B (pooled over the three axes): the mean,
the per-sample standard deviation, the lag-1 autocorrelation, the largest |e| and the
overlapping Allan deviation at tau = 1 s and 10 s. "expected" is what each library's own
definition of its parameter gives:
  dipole  sigma = D sqrt(f_s / 2) for noise density D (docs/magnetometer.md), ADEV = D / sqrt(2 tau);
          drift: std sigma, lag-1 exp(-1 / (f_s tau)).
  Basilisk senNoiseStd is "the standard deviation of Gaussian noise in Tesla" (its module
          documentation), per sample; for white noise ADEV = senNoiseStd / sqrt(tau f_s).
Basilisk is a test-only peer: it is measured here, never used by the library.
"""

import math
import os
import subprocess
import sys
import tempfile

import numpy as np
from Basilisk.architecture import bskLogging, messaging
from Basilisk.simulation import magnetometer
from Basilisk.utilities import SimulationBaseClass, macros

FIELD_T = np.array([2.0e-5, -1.0e-5, 4.0e-5])  # a LEO-sized constant field, sensor axes [T]
TAUS_S = (1.0, 10.0)
SEED = 7


def run_dipole(tool, n, rate_hz, field=FIELD_T, **flags):
    """N samples of dipole-mag-samples with --flag value for each keyword (dashes for _)."""
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "m.bin")
        cmd = [tool, "--samples", str(n), "--out", out, "--rate-Hz", repr(rate_hz),
               "--seed", str(SEED), "--field-T", ",".join(repr(float(f)) for f in field)]
        for key, value in flags.items():
            cmd += ["--" + key.replace("_", "-"), value]
        subprocess.run(cmd, check=True)
        return np.fromfile(out, dtype=np.float64).reshape(n, 3)


def run_basilisk(n, rate_hz, field=FIELD_T, amatrix=None, **attrs):
    """N samples of Basilisk.simulation.magnetometer at f_s, with the attributes given."""
    dt = 1.0 / rate_hz
    sim = SimulationBaseClass.SimBaseClass()
    proc = sim.CreateNewProcess("proc")
    proc.addTask(sim.CreateNewTask("task", macros.sec2nano(dt)))
    tam = magnetometer.Magnetometer()
    tam.ModelTag = "tam"
    tam.RNGSeed = SEED
    for key, value in attrs.items():
        setattr(tam, key, value)
    if amatrix is not None:
        tam.setAMatrix(amatrix)
    sim.AddModelToTask("task", tam)
    state = messaging.SCStatesMsgPayload()
    state.r_BN_N = [7.0e6, 0.0, 0.0]
    state.sigma_BN = [0.0, 0.0, 0.0]  # body = inertial, and dcm_SB is the identity by default
    state_msg = messaging.SCStatesMsg().write(state)
    mag = messaging.MagneticFieldMsgPayload()
    mag.magField_N = [float(f) for f in field]
    mag_msg = messaging.MagneticFieldMsg().write(mag)
    tam.stateInMsg.subscribeTo(state_msg)
    tam.magInMsg.subscribeTo(mag_msg)
    rec = tam.tamDataOutMsg.recorder()
    sim.AddModelToTask("task", rec)
    sim.InitializeSimulation()
    sim.ConfigureStopTime(macros.sec2nano(dt * (n - 1)))
    sim.ExecuteSimulation()
    m = np.array(rec.tam_S)
    if m.shape != (n, 3):
        sys.exit(f"Basilisk gave {m.shape} samples, expected ({n}, 3)")
    return m


def adev(x, m):
    """Overlapping Allan deviation of the series x for clusters of m samples."""
    c = np.concatenate(([0.0], np.cumsum(x)))
    means = (c[m:] - c[:-m]) / m
    d = means[m:] - means[:-m]
    return math.sqrt(0.5 * np.mean(d * d))


def stats(m, rate_hz, field=FIELD_T):
    e = m - field
    out = {"mean": e.mean(), "std": np.sqrt(np.mean(e.var(axis=0))), "max": np.abs(e).max()}
    c = e - e.mean(axis=0)
    out["lag1"] = float(np.mean([np.dot(c[:-1, i], c[1:, i]) / np.dot(c[:, i], c[:, i])
                                 for i in range(3)]))
    for tau in TAUS_S:
        k = int(round(tau * rate_hz))
        out[tau] = math.sqrt(np.mean([adev(e[:, i], k) ** 2 for i in range(3)]))
    return out


def gm_adev(sigma, tau_c, tau):
    """Allan deviation of a first-order Gauss-Markov process of std sigma, correlation time
    tau_c, averaged over tau (continuous time): AVAR = sigma^2 (tau_c/tau)^2
    (2 tau/tau_c - 3 + 4 exp(-tau/tau_c) - exp(-2 tau/tau_c))."""
    x = tau / tau_c
    return sigma / x * math.sqrt(2 * x - 3 + 4 * math.exp(-x) - math.exp(-2 * x))


def main():
    # Basilisk logs "GaussMarkov bounds set tighter than 3 sigma" once per axis and sample
    # (600000 lines for one run below): keep its errors only.
    bskLogging.setDefaultLogLevel(bskLogging.BSK_ERROR)
    tool = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 200000
    rows = []

    def add(label, lib, given, m, rate_hz, exp_std, exp_lag1=0.0, white=True, field=FIELD_T,
            exp_adev=None):
        s = stats(m, rate_hz, field)
        if exp_adev is None:
            exp_adev = {t: exp_std / math.sqrt(t * rate_hz) if white else None for t in TAUS_S}
        rows.append((label, lib, given, s, exp_std, exp_lag1, exp_adev))

    D = 1.0e-7  # T/sqrt(Hz): 100 nT/sqrt(Hz), a coarse MEMS magnetometer
    for fs in (1.0, 10.0, 100.0):
        sig = D * math.sqrt(fs / 2)
        label = f"white D={D * 1e9:g} nT/rtHz, f_s={fs:g} Hz"
        add(label, "dipole", f"noise_density={D:g}", run_dipole(tool, n, fs, noise_density=repr(D)),
            fs, sig)
        add(label, "Basilisk", f"senNoiseStd={D:g} (same number)",
            run_basilisk(n, fs, senNoiseStd=[D] * 3), fs, D)
        add(label, "Basilisk", f"senNoiseStd={sig:.4g} (=D*sqrt(f_s/2))",
            run_basilisk(n, fs, senNoiseStd=[sig] * 3), fs, sig)

    # A constant bias with the noise: the mean is the bias in both.
    fs, b = 10.0, 5.0e-7
    sig = D * math.sqrt(fs / 2)
    label = f"bias {b * 1e9:g} nT + white, f_s={fs:g} Hz"
    add(label, "dipole", f"bias_T={b:g}",
        run_dipole(tool, n, fs, noise_density=repr(D), bias_T=",".join([repr(b)] * 3)), fs, sig)
    add(label, "Basilisk", f"senBias={b:g}",
        run_basilisk(n, fs, senNoiseStd=[sig] * 3, senBias=[b] * 3), fs, sig)

    # A scale factor of 1.1: Basilisk scales (B + noise + bias), dipole's M scales B only.
    label = f"scale 1.1 + white, f_s={fs:g} Hz (mean: of m - B)"
    add(label, "dipole", "matrix=1.1 I",
        run_dipole(tool, n, fs, noise_density=repr(D), scale="1.1"), fs, sig)
    add(label, "Basilisk", "scaleFactor=1.1",
        run_basilisk(n, fs, senNoiseStd=[sig] * 3, scaleFactor=1.1), fs, sig)

    # First-order Gauss-Markov drift, sigma 200 nT, tau 10 s, at 10 Hz. Basilisk has one error
    # process: AMatrix = phi I and senNoiseStd = sigma sqrt(1 - phi^2) make it this process.
    sd, tau = 2.0e-7, 10.0
    phi = math.exp(-1.0 / (fs * tau))
    label = f"GM drift sigma={sd * 1e9:g} nT, tau={tau:g} s, f_s={fs:g} Hz"
    gm = {t: gm_adev(sd, tau, t) for t in TAUS_S}
    add(label, "dipole", f"drift={sd:g},{tau:g}",
        run_dipole(tool, n, fs, drift=f"{sd!r},{tau!r}"), fs, sd, phi, exp_adev=gm)
    q = sd * math.sqrt(1 - phi * phi)
    gm_matrix = (phi * np.eye(3)).tolist()
    add(label, "Basilisk", f"AMatrix={phi:.5f} I, senNoiseStd={q:.4g}",
        run_basilisk(n, fs, amatrix=gm_matrix, senNoiseStd=[q] * 3), fs, sd, phi, exp_adev=gm)
    # Where each drift starts: the std of sample 0 over 100 seeds x 3 axes.
    first = {"dipole": [], "Basilisk": []}
    global SEED
    for seed in range(1, 101):
        SEED = seed
        first["dipole"].append(run_dipole(tool, 1, fs, drift=f"{sd!r},{tau!r}")[0] - FIELD_T)
        first["Basilisk"].append(run_basilisk(2, fs, amatrix=gm_matrix,
                                              senNoiseStd=[q] * 3)[0] - FIELD_T)
    SEED = 7
    for lib, e in first.items():
        print(f"# GM drift, sample 0 over 100 seeds: {lib} std {np.std(e) * 1e9:.1f} nT "
              f"(stationary sigma {sd * 1e9:g} nT; one step's noise {q * 1e9:.1f} nT)")

    # walkBounds: with the default AMatrix (0) and with AMatrix = I (a random walk).
    label = "walkBounds=1e-7 on white senNoiseStd=1e-7 (AMatrix default)"
    add(label, "Basilisk", "walkBounds=1e-7", run_basilisk(n, fs, senNoiseStd=[D] * 3,
                                                          walkBounds=[1e-7] * 3), fs, D)
    label = "walkBounds=3e-7, AMatrix=I, senNoiseStd=1e-8"
    add(label, "Basilisk", "walkBounds=3e-7", run_basilisk(n, fs, amatrix=np.eye(3).tolist(),
                                                          senNoiseStd=[1e-8] * 3,
                                                          walkBounds=[3e-7] * 3),
        fs, float("nan"), float("nan"), white=False)
    label = "AMatrix=I, senNoiseStd=1e-8, walkBounds default"
    add(label, "Basilisk", "walkBounds=0", run_basilisk(n, fs, amatrix=np.eye(3).tolist(),
                                                       senNoiseStd=[1e-8] * 3),
        fs, float("nan"), float("nan"), white=False)

    # Saturation at 30 uT: the z axis (40 uT) is clamped in both; dipole also quantises.
    label = "saturation 30 uT (z = 40 uT), no noise"
    for lib, m in (("dipole", run_dipole(tool, n, fs, range_T="3e-5")),
                   ("Basilisk", run_basilisk(n, fs, maxOutput=3e-5, minOutput=-3e-5))):
        print(f"# {label}: {lib} z = {m[:, 2].min() * 1e6:.6f} .. {m[:, 2].max() * 1e6:.6f} uT")

    print(f"# N = {n} samples per axis, 3 axes pooled; field B = {FIELD_T * 1e6} uT; "
          f"errors e = m - B in nT; ADEV overlapping")
    print("| setting | library | given | mean | std (expected) | std/expected | lag-1 (expected)"
          " | max abs | ADEV 1 s (expected) | ADEV 10 s (expected) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for label, lib, given, s, exp_std, exp_lag1, exp_adev in rows:
        def pair(v, e):
            return f"{v * 1e9:.3f} ({e * 1e9:.3f})" if e is not None and not math.isnan(e) \
                else f"{v * 1e9:.3f}"
        ratio = f"{s['std'] / exp_std:.4f}" if not math.isnan(exp_std) else "-"
        lag = f"{s['lag1']:.4f}" + (f" ({exp_lag1:.4f})" if not math.isnan(exp_lag1) else "")
        print(f"| {label} | {lib} | {given} | {s['mean'] * 1e9:.3f} | {pair(s['std'], exp_std)} | "
              f"{ratio} | {lag} | {s['max'] * 1e9:.1f} | "
              + " | ".join(pair(s[t], exp_adev[t]) for t in TAUS_S) + " |")
    # The sample std's relative standard error for white noise: 1 / sqrt(2 * 3N).
    print(f"# 4-sigma band of std/expected for white noise: 1 +- {4 / math.sqrt(6 * n):.4f}")


if __name__ == "__main__":
    main()
