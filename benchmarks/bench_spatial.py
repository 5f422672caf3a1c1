"""Spatial-model timings: mechmanip against scipy's Rotation (and plain NumPy), in one run.

Run with ``python benchmarks/bench_spatial.py [--n 10000] [--repeat 7]``. Prints,
for single calls and for stacks of ``n`` items, the time of each side and the
ratio mechmanip / peer (< 1 means mechmanip is faster); the targets of issue 18
are single conversions within 1.5x of scipy's single-rotation call and batched
conversions within 2x of scipy on 10,000 items. It also times building ``n``
contacts from arrays (target: 10,000 in under 5 ms) against the loop of
``Contact`` objects. modern_robotics is timed when it is installed (it is not
on this machine's package index). Not part of the unit suite.
"""

from __future__ import annotations

import argparse
import os
import time
from collections.abc import Callable

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # the targets are for one core
os.environ.setdefault("OMP_NUM_THREADS", "1")

import ctypes
import sys

import numpy as np
from scipy.spatial.transform import Rotation, Slerp

from mechmanip import spatial
from mechmanip.contact import Contact, ContactSet

try:  # optional peer
    import modern_robotics as mr  # type: ignore[import-not-found]
except ImportError:  # pragma: no cover - depends on the machine
    mr = None


def steady_allocator() -> bool:
    """Keep freed memory in the process (glibc): a fresh 10,000 x 3 x 3 result otherwise comes
    from new pages on every call, and the page faults (not the arithmetic) dominate the time of
    whichever side happens to allocate last. Applied to both sides alike."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL("libc.so.6")
    except OSError:
        return False
    m_trim_threshold, m_mmap_threshold = -1, -3
    big = 1 << 28
    return bool(libc.mallopt(m_trim_threshold, big)) and bool(
        libc.mallopt(m_mmap_threshold, 1 << 24)
    )


def best(fn: Callable[[], object], repeat: int, number: int) -> float:
    """The best of ``repeat`` runs of ``number`` calls, in seconds per call."""
    for _ in range(min(number, 50)):  # warm up: compiled kernels, caches, the allocator
        fn()
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        for _ in range(number):
            fn()
        times.append((time.perf_counter() - start) / number)
    return min(times)


def _sq(q: np.ndarray) -> np.ndarray:
    """scipy's (x, y, z, w) of our (w, x, y, z)."""
    return np.concatenate((q[..., 1:], q[..., :1]), axis=-1)


def cases(n: int) -> list[tuple[str, Callable[[], object], Callable[[], object], str]]:
    rng = np.random.default_rng(0)
    rs = spatial.random_rotations(n, rng=1)
    qs = spatial.random_quaternions(n, rng=2)
    qs2 = spatial.random_quaternions(n, rng=3)
    axes = rng.standard_normal((n, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    angles = rng.uniform(-np.pi, np.pi, n)
    rv = axes * angles[:, None]
    eul = rng.uniform(0.1, 3.0, (n, 3))
    pts = rng.standard_normal((n, 3))
    ts = spatial.transform(rs, rng.standard_normal((n, 3)))
    ts2 = np.roll(ts, 1, axis=0)
    xi = rng.standard_normal((n, 6))
    tt = rng.uniform(0, 1, n)
    r0, q0, q1, a0, t0, v0, e0, p0, T0, T1 = (
        rs[0],
        qs[0],
        qs2[0],
        axes[0],
        float(angles[0]),
        rv[0],
        eul[0],
        pts[0],
        ts[0],
        ts2[0],
    )
    sq, sq2 = _sq(qs), _sq(qs2)
    sq0, sq1 = sq[0], sq2[0]
    key = Rotation.from_quat(np.stack((sq0, sq1)))
    single = [
        (
            "axis-angle -> R",
            lambda: spatial.rotation_from_axis_angle(a0, t0),
            lambda: Rotation.from_rotvec(a0 * t0).as_matrix(),
            "scipy",
        ),
        (
            "rotvec -> R",
            lambda: spatial.rotation_from_rotation_vector(v0),
            lambda: Rotation.from_rotvec(v0).as_matrix(),
            "scipy",
        ),
        (
            "R -> rotvec",
            lambda: spatial.rotation_vector_from_rotation(r0),
            lambda: Rotation.from_matrix(r0).as_rotvec(),
            "scipy",
        ),
        (
            "R -> axis-angle",
            lambda: spatial.axis_angle_from_rotation(r0),
            lambda: Rotation.from_matrix(r0).as_rotvec(),
            "scipy",
        ),
        (
            "R -> quaternion",
            lambda: spatial.quaternion_from_rotation(r0),
            lambda: Rotation.from_matrix(r0).as_quat(),
            "scipy",
        ),
        (
            "quaternion -> R",
            lambda: spatial.rotation_from_quaternion(q0),
            lambda: Rotation.from_quat(sq0).as_matrix(),
            "scipy",
        ),
        (
            "R -> ZYZ",
            lambda: spatial.euler_zyz_from_rotation(r0),
            lambda: Rotation.from_matrix(r0).as_euler("ZYZ"),
            "scipy",
        ),
        (
            "ZYZ -> R",
            lambda: spatial.rotation_from_euler_zyz(*e0),
            lambda: Rotation.from_euler("ZYZ", e0).as_matrix(),
            "scipy",
        ),
        (
            "quaternion product",
            lambda: spatial.quaternion_multiply(q0, q1),
            lambda: (Rotation.from_quat(sq0) * Rotation.from_quat(sq1)).as_quat(),
            "scipy",
        ),
        (
            "quaternion rotate point",
            lambda: spatial.quaternion_rotate(q0, p0),
            lambda: Rotation.from_quat(sq0).apply(p0),
            "scipy",
        ),
        (
            "slerp",
            lambda: spatial.slerp(q0, q1, 0.3),
            lambda: Slerp([0.0, 1.0], key)(0.3).as_quat(),
            "scipy",
        ),
        (
            "compose transforms",
            lambda: spatial.compose_transforms(T1, T0),
            lambda: T1 @ T0,
            "numpy",
        ),
        (
            "transform a point",
            lambda: spatial.transform_point(T0, p0),
            lambda: T0[:3, :3] @ p0 + T0[:3, 3],
            "numpy",
        ),
    ]
    batched = [
        (
            "axis-angle -> R",
            lambda: spatial.rotation_from_axis_angle(axes, angles),
            lambda: Rotation.from_rotvec(rv).as_matrix(),
            "scipy",
        ),
        (
            "rotvec -> R",
            lambda: spatial.rotation_from_rotation_vector(rv),
            lambda: Rotation.from_rotvec(rv).as_matrix(),
            "scipy",
        ),
        (
            "R -> rotvec",
            lambda: spatial.rotation_vector_from_rotation(rs),
            lambda: Rotation.from_matrix(rs).as_rotvec(),
            "scipy",
        ),
        (
            "R -> axis-angle",
            lambda: spatial.axis_angle_from_rotation(rs),
            lambda: Rotation.from_matrix(rs).as_rotvec(),
            "scipy",
        ),
        (
            "R -> quaternion",
            lambda: spatial.quaternion_from_rotation(rs),
            lambda: Rotation.from_matrix(rs).as_quat(),
            "scipy",
        ),
        (
            "quaternion -> R",
            lambda: spatial.rotation_from_quaternion(qs),
            lambda: Rotation.from_quat(sq).as_matrix(),
            "scipy",
        ),
        (
            "R -> ZYZ",
            lambda: spatial.euler_zyz_from_rotation(rs),
            lambda: Rotation.from_matrix(rs).as_euler("ZYZ"),
            "scipy",
        ),
        (
            "ZYZ -> R",
            lambda: spatial.rotation_from_euler_zyz(eul[:, 0], eul[:, 1], eul[:, 2]),
            lambda: Rotation.from_euler("ZYZ", eul).as_matrix(),
            "scipy",
        ),
        (
            "quaternion product",
            lambda: spatial.quaternion_multiply(qs, qs2),
            lambda: (Rotation.from_quat(sq) * Rotation.from_quat(sq2)).as_quat(),
            "scipy",
        ),
        (
            "quaternion rotate point",
            lambda: spatial.quaternion_rotate(qs, pts),
            lambda: Rotation.from_quat(sq).apply(pts),
            "scipy",
        ),
        (
            "compose transforms",
            lambda: spatial.compose_transforms(ts2, ts),
            lambda: ts2 @ ts,
            "numpy",
        ),
        (
            "transform points (one T)",
            lambda: spatial.transform_point(T0, pts),
            lambda: pts @ T0[:3, :3].T + T0[:3, 3],
            "numpy",
        ),
        (
            "twists to another frame",
            lambda: spatial.transform_twists(ts, xi),
            lambda: np.einsum("nij,nj->ni", spatial.adjoint(ts), xi),
            "numpy (adjoint)",
        ),
        (
            "exp of twists",
            lambda: spatial.transform_from_twist(xi, tt),
            lambda: spatial.transform_from_twist(xi, tt),
            "itself",
        ),
    ]
    if mr is not None:  # pragma: no cover - optional
        x0 = xi[0]
        single.append(
            (
                "exp of a twist",
                lambda: spatial.transform_from_twist(x0),
                lambda: mr.MatrixExp6(mr.VecTose3(x0)),
                "modern_robotics",
            )
        )
    return [("single", *c) for c in single] + [(f"{n:,}", *c) for c in batched]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--n", type=int, default=10_000)
    parser.add_argument("--repeat", type=int, default=7)
    args = parser.parse_args()
    print(f"glibc allocator kept steady (mallopt): {steady_allocator()}")
    print(f"{'items':>8}  {'operation':<26} {'mechmanip':>12} {'peer':>12}  ratio  peer")
    for items, name, ours, theirs, peer in cases(args.n):
        number = 2000 if items == "single" else 5
        t_ours = best(ours, args.repeat, number)
        t_peer = best(theirs, args.repeat, number)
        print(
            f"{items:>8}  {name:<26} {t_ours * 1e6:10.2f}us {t_peer * 1e6:10.2f}us"
            f"  {t_ours / t_peer:5.2f}  {peer}"
        )
    rng = np.random.default_rng(5)
    p = rng.standard_normal((args.n, 3))
    nrm = rng.standard_normal((args.n, 3))
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    mu = rng.uniform(0, 1, args.n)
    t_set = best(lambda: ContactSet(p, nrm, mu), args.repeat, 5)
    t_loop = best(
        lambda: [Contact(a, b, float(m)) for a, b, m in zip(p, nrm, mu, strict=True)], 2, 1
    )
    s = ContactSet(p, nrm, mu)
    t_list = best(s.to_contacts, 2, 1)
    print(
        f"\n{args.n:,} contacts: ContactSet from arrays {t_set * 1e3:.2f} ms (target < 5 ms); "
        f"a loop of Contact {t_loop * 1e3:.1f} ms ({t_loop / t_set:.0f}x); "
        f"ContactSet.to_contacts {t_list * 1e3:.1f} ms"
    )
    loops = [
        (
            "axis-angle -> R",
            lambda: [
                spatial.rotation_from_axis_angle(a, float(t))
                for a, t in zip(s.normals, mu, strict=True)
            ],
            lambda: spatial.rotation_from_axis_angle(s.normals, mu),
        ),
        (
            "transform points",
            lambda: [spatial.transform_point(np.eye(4), x) for x in p],
            lambda: spatial.transform_point(np.eye(4), p),
        ),
    ]
    for name, loop, batch in loops:
        t_loop = best(loop, 2, 1)
        t_batch = best(batch, args.repeat, 5)
        print(f"{name}: a loop of single calls {t_loop / t_batch:.0f}x the batched call")


if __name__ == "__main__":
    main()
