#!/usr/bin/env python3
"""The quadratic-form numpy scan of Strategy II (issue 14): the best peer a numpy user who knows
the problem writes for the dissertation's 975061-case scan.

The debris starts at r0 = r0 d on the sphere (109) and collides at t_c, so its velocity is linear
in r0, v0 = M(t_c) r0 with M = -Phi_rv(t_c)^-1 Phi_rr(t_c) (eqs. (32)-(34)), and so is its path:
r(t) = A(t) r0 with A(t) = Phi_rr(t) + Phi_rv(t) M(t_c). Hence |r(t)|^2 = r0^T Q(t) r0 with the
3x3 form Q = A^T A: one form per (t, t_c) serves all 73 x 37 = 2701 directions, and one matrix
product (directions x 6 monomials) @ (6 x samples) evaluates every direction at every sample.
r(t) is sampled every second on [0, t_c] (the plain numpy peer's step); r_max is the largest
sample, so it is short of the continuous maximum by up to ~|r''| (0.5 s)^2 / 2.

The product is taken a block of `DIRECTION_BLOCK` directions at a time: the whole (2701, k)
product of one t_c is ~45 MB, which goes to memory and back before its max is taken, while a
block's (32, k) product stays in cache (7x less CPU time on this machine, same r_max bits; 16-128
directions per block were measured, 32 was the fastest).

Run as a script it times the scan on one thread (OPENBLAS_NUM_THREADS=1 etc. are set before
numpy is imported) and writes r_max to a .npy file: bench_python.py calls `measure`, which runs it
in a child process so that the BLAS of the parent keeps its own thread setting.
"""
import json
import os
import subprocess
import sys
import tempfile

if __name__ == "__main__":
    for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ[_var] = "1"

import numpy as np  # noqa: E402


def stm_blocks(n, t):
    """Phi_rr(t), Phi_rv(t) of the CW STM (RSW, textbook formulas), shape (..., 3, 3) each."""
    t = np.asarray(t, dtype=float)
    s, c = np.sin(n * t), np.cos(n * t)
    z, o = np.zeros_like(t), np.ones_like(t)
    rr = np.stack([np.stack([4 - 3 * c, z, z], -1), np.stack([6 * (s - n * t), o, z], -1),
                   np.stack([z, z, c], -1)], -2)
    rv = np.stack([np.stack([s / n, 2 * (1 - c) / n, z], -1),
                   np.stack([2 * (c - 1) / n, (4 * s - 3 * n * t) / n, z], -1),
                   np.stack([z, z, s / n], -1)], -2)
    return rr, rv


def sphere_rsw(theta_deg, phi_deg, r0):
    """The sphere (109) in its CW1960 frame, converted to RSW: (n_theta * n_phi, 3) km."""
    th, ph = np.meshgrid(np.radians(theta_deg), np.radians(phi_deg), indexing="ij")
    d = np.stack([np.sin(ph) * np.cos(th), np.sin(ph) * np.sin(th), np.cos(ph)], -1) * r0
    return np.stack([d[..., 1], -d[..., 0], d[..., 2]], -1).reshape(-1, 3)


DIRECTION_BLOCK = 32


def quadform_scan(theta_deg, phi_deg, tc, n, r0=3.0, step=1.0):
    """r_max (km), shape (n_theta, n_phi, n_tc): max over t = 0, step, ..., <= t_c of |r(t)|."""
    rp = sphere_rsw(theta_deg, phi_deg, r0)
    x, y, z = rp.T
    mono = np.stack([x * x, y * y, z * z, 2 * x * y, 2 * x * z, 2 * y * z], -1)  # (P, 6)
    iu = ([0, 1, 2, 0, 0, 1], [0, 1, 2, 1, 2, 2])
    tk = np.arange(0.0, float(np.max(tc)) + step / 2, step)
    rr_t, rv_t = stm_blocks(n, tk)  # tabulated once for every t_c
    out = np.empty((rp.shape[0], len(tc)))
    for j, t_c in enumerate(tc):
        rr_c, rv_c = stm_blocks(n, t_c)
        m = -np.linalg.solve(rv_c, rr_c)  # v0 = M r0
        k = int(np.floor(t_c / step)) + 1
        a = rr_t[:k] + rv_t[:k] @ m  # r(t_k) = A_k r0
        q = np.einsum("kji,kjl->kil", a, a)  # Q_k = A_k^T A_k
        q6 = np.ascontiguousarray(q[:, iu[0], iu[1]].T)  # (6, k)
        for p0 in range(0, mono.shape[0], DIRECTION_BLOCK):  # |r(t_k)|^2, a block of directions
            out[p0:p0 + DIRECTION_BLOCK, j] = (mono[p0:p0 + DIRECTION_BLOCK] @ q6).max(axis=1)
    np.sqrt(out, out=out)
    return out.reshape(len(theta_deg), len(phi_deg), len(tc))


def measure(theta_deg, phi_deg, tc, n, r0=3.0):
    """Runs the scan in a one-thread child process; returns (r_max, CPU seconds, wall seconds)."""
    with tempfile.TemporaryDirectory() as tmp:
        inputs = os.path.join(tmp, "in.npz")
        np.savez(inputs, theta=theta_deg, phi=phi_deg, tc=tc, n=n, r0=r0)
        res = subprocess.run([sys.executable, os.path.abspath(__file__), inputs, tmp],
                             check=True, capture_output=True, text=True)
        times = json.loads(res.stdout.strip().splitlines()[-1])
        return np.load(os.path.join(tmp, "r_max.npy")), times["cpu"], times["wall"]


def _main(inputs, out_dir):
    import time
    d = np.load(inputs)
    args = (d["theta"], d["phi"], d["tc"], float(d["n"]), float(d["r0"]))
    quadform_scan(args[0], args[1], args[2][:3], *args[3:])  # warm up
    cpu, wall = time.process_time(), time.perf_counter()
    r_max = quadform_scan(*args)
    cpu, wall = time.process_time() - cpu, time.perf_counter() - wall
    np.save(os.path.join(out_dir, "r_max.npy"), r_max)
    print(json.dumps({"cpu": cpu, "wall": wall}))


if __name__ == "__main__":
    _main(sys.argv[1], sys.argv[2])
