"""Monte Carlo Pc on a Dask LocalCluster: samples/s with 1 and 2 worker processes (issue 15).

Runs ``cwpy.monte_carlo_pc(client=...)`` on the fast coast encounter of
bench/bench_monte_carlo.cpp (0.5 km/s, +- 10 s, 30 m / 10 m miss, hbr 20 m) on a LocalCluster of
1 and 2 single-threaded worker processes, and once without a client on one thread for reference.
Checks that every run gives the same hit count (same seed) and prints samples/s (wall clock, the
cluster already started and warmed up), the scaling, and the workers' CPU seconds (so samples per
CPU second, and how much of a core each worker got: on a shared machine the wall-clock scaling
is bounded by the cores the other load leaves).

Usage::

    PYTHONPATH=build/dev/python python bench/bench_monte_carlo_dask.py [--samples 2e8]
        [--chunk 4194304] [--workers 1 2]
"""
import argparse
import time

import numpy as np

import cwpy


def encounter():
    n = cwpy.mean_motion(7000.0)
    x0 = np.array([0.03, 0.0, 0.01, 0.0, 0.5, 0.0])
    p = np.diag([0.0025, 0.01, 0.0016, 1e-12, 1e-12, 1e-12])
    p[0, 1] = p[1, 0] = 0.3 * 0.05 * 0.1
    return dict(x0=x0, covariance=p, window=(-10.0, 10.0), hbr=0.02, n=n)


def _cpu_seconds():
    return time.process_time()


def timed(samples, chunk, seed, **kw):
    enc = encounter()
    start = time.perf_counter()
    res = cwpy.monte_carlo_pc(enc["x0"], enc["covariance"], enc["window"], enc["hbr"], samples,
                              n=enc["n"], seed=seed, chunk_size=chunk, **kw)
    return res, time.perf_counter() - start


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=float, default=2e8)
    ap.add_argument("--chunk", type=int, default=1 << 22)
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--seed", type=int, default=5)
    args = ap.parse_args()
    samples = int(args.samples)
    from distributed import Client, LocalCluster

    cpu0 = _cpu_seconds()
    local, t_local = timed(samples, args.chunk, args.seed, threads=1)
    cpu = _cpu_seconds() - cpu0
    print(f"no client, 1 thread: {samples / t_local / 1e6:8.2f} M samples/s  hits {local.hits}; "
          f"{samples / cpu / 1e6:.2f} M samples per CPU s")
    rates = {}
    for w in args.workers:
        with LocalCluster(n_workers=w, threads_per_worker=1, processes=True,
                          dashboard_address=None) as cluster, Client(cluster) as client:
            timed(min(samples, 1 << 22), args.chunk, args.seed, client=client)  # warm-up
            cpu0 = client.run(_cpu_seconds)
            res, t = timed(samples, args.chunk, args.seed, client=client)
            cpu1 = client.run(_cpu_seconds)
            cpu = sum(cpu1[k] - cpu0[k] for k in cpu1)
            rates[w] = samples / t
            same = "same hits" if res.hits == local.hits else f"HITS DIFFER ({res.hits})"
            print(f"LocalCluster {w} worker(s) x 1 thread: {rates[w] / 1e6:8.2f} M samples/s  {same}; "
                  f"workers' CPU {cpu:.1f} s = {samples / cpu / 1e6:.2f} M samples per CPU s, "
                  f"{cpu / t / w:.2f} core per worker")
    if 1 in rates:
        for w, r in rates.items():
            print(f"scaling {w} worker(s) / 1: {r / rates[1]:.2f}")


if __name__ == "__main__":
    main()
