"""Thread safety: the batch calls release the GIL; the same batch run from several Python threads,
and the C++ collision engine with 1 and N threads, give bit-identical results."""
import sys
import threading
import time

import numpy as np
import pytest

import cwpy

N = cwpy.mean_motion(6378.0 + 220.0)
X0 = np.array([0.4, -2.1, 1.3, 2e-4, -1.5e-3, 7e-4])
COUNT = 100_000


def _burn():
    return cwpy.LinearMassBurn(m0=780.0, mdot=0.1, ve=[0.3, -1.0, 0.9], on="chief", start=100.0,
                               duration=2000.0, dry_mass=650.0)


def _inputs():
    rng = np.random.default_rng(42)
    x0 = rng.normal(size=(COUNT, 6)) * [1, 1, 1, 1e-3, 1e-3, 1e-3]
    t = np.linspace(-3000.0, 9000.0, COUNT)
    return x0, t


BATCHES = {
    "stm": lambda x0, t: cwpy.stm(t[: COUNT // 4], n=N),
    "propagate": lambda x0, t: cwpy.propagate(x0, t, N),
    "propagate_burns": lambda x0, t: cwpy.propagate(x0, t, N, burns=[_burn()]),
    "covariance": lambda x0, t: cwpy.propagate_covariance(np.eye(6), t[: COUNT // 4], N),
    "collision_velocity": lambda x0, t: cwpy.collision_velocity(
        x0[: COUNT // 2, :3], np.linspace(100.0, 2500.0, COUNT // 2), N),
    "sici": lambda x0, t: cwpy.sici(t * 1e-2)[0],
    "collision_map": lambda x0, t: cwpy.collision_map(
        2.0, np.linspace(0, 350, 8), np.linspace(5, 175, 6), np.linspace(300.0, 5000.0, 40), N,
        7000.0, threads=1).r_max,
}


def _bytes(a):
    return np.ascontiguousarray(a).tobytes()


@pytest.mark.parametrize("name", sorted(BATCHES))
def test_batch_releases_the_gil(name):
    """While a batch's C++ loop runs in a worker thread, the main thread gets the GIL.

    A property, not a race: the switch interval is set far longer than the test, so the
    interpreter never takes the GIL from the worker, and the main thread can run only where the
    worker gives it up. A profile hook on the worker marks its calls into ``cwpy._core``; the main
    thread, each time it runs, looks whether the worker is inside one (then the C++ side released
    the GIL), else sleeps, handing the GIL back. The worker repeats the batch until the main thread
    has seen it inside (a loaded machine may not schedule the main thread within one short batch;
    it is seen within the first few). Held for the whole loop, the main thread would run only
    outside the ``_core`` calls (numpy's own releases), and the worker would give up at the deadline.
    """
    x0, t = _inputs()
    call = BATCHES[name]
    in_core = [False]  # the worker is inside a cwpy._core function
    seen_inside = [False]
    done = threading.Event()

    def mark_core_calls(frame, event, arg):
        if event.startswith("c_") and getattr(arg, "__module__", None) == "cwpy._core":
            in_core[0] = event == "c_call"  # c_return / c_exception: out again

    def worker():
        deadline = time.monotonic() + 20.0
        sys.setprofile(mark_core_calls)
        try:
            while not seen_inside[0] and time.monotonic() < deadline:
                call(x0, t)
        finally:
            sys.setprofile(None)
            done.set()

    interval = sys.getswitchinterval()
    sys.setswitchinterval(100.0)
    try:
        th = threading.Thread(target=worker)
        th.start()
        while not (seen_inside[0] or done.is_set()):
            seen_inside[0] = in_core[0]
            if not seen_inside[0]:
                time.sleep(1e-4)  # hands the GIL back to the worker
        th.join()
    finally:
        sys.setswitchinterval(interval)
    assert seen_inside[0], f"{name}: the main thread never ran during the batch's C++ loop (GIL held)"


@pytest.mark.parametrize("name", sorted(BATCHES))
def test_same_batch_from_several_threads_is_bit_identical(name):
    x0, t = _inputs()
    call = BATCHES[name]
    ref = _bytes(call(x0, t))
    results = [None] * 4
    errors = []

    def worker(k):
        try:
            results[k] = _bytes(call(x0, t))
        except Exception as exc:  # pragma: no cover - reported below
            errors.append(exc)

    threads = [threading.Thread(target=worker, args=(k,)) for k in range(4)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert not errors
    assert all(r == ref for r in results)


@pytest.mark.parametrize("threads", [2, 3, 4, 7, 64, 1000])
def test_collision_engine_bit_identical_for_any_thread_count(threads):
    theta = np.linspace(0.0, 350.0, 12)
    phi = np.linspace(0.0, 180.0, 7)  # includes the poles (z0 = +-r0) and the equator
    tc = np.concatenate([np.linspace(-100.0, 6000.0, 23), [np.pi / N, 2 * np.pi / N]])  # singular
    one = cwpy.collision_map(3.0, theta, phi, tc, N, 7000.0, threads=1)
    many = cwpy.collision_map(3.0, theta, phi, tc, N, 7000.0, threads=threads)
    assert (one.status != 0).any() and (one.status == 0).any()
    for field in ("v0", "v0_vec", "r_max", "t_r_max", "y_max", "status"):
        assert _bytes(getattr(one, field)) == _bytes(getattr(many, field)), field


def test_collision_engine_from_several_python_threads():
    args = (3.0, np.linspace(0.0, 350.0, 10), np.linspace(5.0, 175.0, 5),
            np.linspace(200.0, 5000.0, 30), N, 7000.0)
    ref = cwpy.collision_map(*args, threads=2)
    out = [None] * 3

    def worker(k):
        out[k] = cwpy.collision_map(*args, threads=2)

    ths = [threading.Thread(target=worker, args=(k,)) for k in range(3)]
    for th in ths:
        th.start()
    for th in ths:
        th.join()
    for m in out:
        assert _bytes(m.r_max) == _bytes(ref.r_max) and _bytes(m.v0_vec) == _bytes(ref.v0_vec)
