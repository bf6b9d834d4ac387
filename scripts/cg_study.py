#!/usr/bin/env python3
"""The block CG of temporal matting, studied offline: preconditioners on one block system, and
where the iterations and their time go over a run.

Reads the file that `T3D_MATTING_DUMP=FILE` makes the CPU solver write (the costliest block of the
run: see block_matting_cpu.cpp), rebuilds A = D + sum of the window matrices, and counts the PCG
iterations each preconditioner needs from the solver's warm start under the solver's stopping
rule (|r| <= tol * max(|b|, lambda)). Also: where the slowest eigenmode lives and how the error
of the current frame's unknowns falls over the Jacobi iterations. Needs numpy and scipy
(/usr/bin/python3 on Debian: python3-numpy, python3-scipy).

  T3D_MATTING_DUMP=/tmp/blk.txt build/bin/tele3d_bench \
      --benchmark_filter=matting/temporal_actor1_640x480/cpu --benchmark_min_time=30
  /usr/bin/python3 scripts/cg_study.py /tmp/blk.txt

With --profile FILE it instead bins the rows that T3D_MATTING_PROFILE=2 prints on stderr (CPU
backend) by the unknown fraction of the block's current-frame context: blocks, mean CG
iterations, mean windows and share of the CG work (windows x iterations).

With --cuda-profile FILE it reads the rows the CUDA backend prints under T3D_MATTING_PROFILE=2
(each block's windows, iterations and CG time) and fits the time of one iteration of a block
(blocks of 20 iterations or more) to windows and variables by least squares.
"""
import sys

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla

TOL, LAMBDA = 1e-6, 100.0  # TemporalMattingOptions' defaults


def load(path):
    with open(path) as f:
        n, ew, eh, frames, iters, windows, _block = map(int, f.readline().split())
        d, b, x0, xs = (np.zeros(n) for _ in range(4))
        rows, cols, vals = [], [], []
        for line in f:
            t = line.split()
            if t[0] == "d":
                i = int(t[1])
                d[i], b[i], x0[i], xs[i] = map(float, t[2:6])
            else:
                rows.append(int(t[1]))
                cols.append(int(t[2]))
                vals.append(float(t[3]))
    a = (sp.coo_matrix((vals, (rows, cols)), shape=(n, n)).tocsr() + sp.diags(d)).tocsr()
    return dict(n=n, ew=ew, eh=eh, frames=frames, iters=iters, windows=windows, d=d, b=b, x0=x0, xs=xs, A=a)


def pcg(a, b, x0, minv, max_iter=5000, each=None):
    """The solver's PCG (block_cg_impl.h): returns the solution and the iterations. `each(k, x)`,
    if given, sees the iterate before every iteration k."""
    x = x0.copy()
    r = b - a @ x
    z = minv(r)
    p = z.copy()
    rz = r @ z
    limit2 = TOL * TOL * max(b @ b, LAMBDA * LAMBDA)
    k = 0
    while k < max_iter and r @ r > limit2:
        if each:
            each(k, x)
        ap = a @ p
        step = rz / (p @ ap)
        x += step * p
        r -= step * ap
        z = minv(r)
        rz_new = r @ z
        p = z + rz_new / rz * p
        rz = rz_new
        k += 1
    return x, k


def block_jacobi(a, key):
    """Exact inverses of the diagonal blocks of A whose variables share `key`."""
    inverses = []
    for u in np.unique(key):
        g = np.where(key == u)[0]
        inverses.append((g, np.linalg.inv(a[g][:, g].toarray())))

    def apply(r):
        z = np.zeros_like(r)
        for g, inv in inverses:
            z[g] = inv @ r[g]
        return z

    return apply, len(inverses)


def two_level(a, dg, key, multiplicative):
    """Jacobi plus a coarse correction on piecewise-constant aggregates (key < 0: no aggregate).
    Multiplicative: coarse, Jacobi, coarse (symmetric; two extra products with A per iteration)."""
    rows = np.where(key >= 0)[0]
    _, cols = np.unique(key[rows], return_inverse=True)
    p = sp.csr_matrix((np.ones(len(rows)), (rows, cols)), shape=(a.shape[0], cols.max() + 1))
    coarse_inv = np.linalg.inv((p.T @ a @ p).toarray())
    q = lambda r: p @ (coarse_inv @ (p.T @ r))
    if not multiplicative:
        return (lambda r: r / dg + q(r)), p.shape[1]

    def apply(r):
        z = q(r)
        z2 = (r - a @ z) / dg
        return z + z2 - q(a @ z2)

    return apply, p.shape[1]


def main(path):
    s = load(path)
    a, b, x0, n = s["A"], s["b"], s["x0"], s["n"]
    ew, eh = s["ew"], s["eh"]
    plane = ew * eh
    i = np.arange(n)
    t, y, x = i // plane, (i % plane) // ew, i % ew
    unknown = s["d"] < 0.5 * LAMBDA
    current = t == s["frames"] // 2
    dg = a.diagonal()
    exact = sla.spsolve(a.tocsc(), b)
    print(f"block: {ew}x{eh}x{s['frames']} = {n} variables, {s['windows']} windows, {a.nnz} nonzeros; "
          f"the solver ran {s['iters']} iterations; |x_solver - x_exact| max {abs(s['xs'] - exact).max():.1e}")
    print(f"unknown variables {unknown.sum()}; of the current frame {(unknown & current).sum()} of {plane}")

    results = []

    def report(name, minv, size=""):
        xk, k = pcg(a, b, x0, minv)
        results.append((name, size, k, abs(xk - exact).max()))

    report("Jacobi (the solver's)", lambda r: r / dg)
    _, cold = pcg(a, b, np.zeros(n), lambda r: r / dg)
    results.append(("Jacobi, cold start (x0 = 0)", "", cold, float("nan")))
    lower, upper = sp.tril(a, format="csr"), sp.triu(a, format="csr")
    report("symmetric Gauss-Seidel (natural order)",
           lambda r: sla.spsolve_triangular(upper, dg * sla.spsolve_triangular(lower, r, lower=True), lower=False))
    for cx, cy, ct in [(1, 1, 3), (2, 2, 1), (4, 4, 1), (8, 6, 1), (8, 8, 3)]:
        minv, cells = block_jacobi(a, (t // ct) * 1_000_000 + (y // cy) * 1000 + x // cx)
        report(f"block Jacobi, cells {cx}x{cy}x{ct}", minv, f"{cells} cells")
    for k in [2, 4, 8]:
        key = t * 1_000_000 + (y // k) * 1000 + x // k
        for mult in (False, True):
            minv, nc = two_level(a, dg, key, mult)
            report(f"two-level {'multiplicative' if mult else 'additive'}, {k}x{k} aggregates", minv, f"{nc} coarse")
    ilu = sla.spilu(a.tocsc(), fill_factor=5, drop_tol=1e-4, permc_spec="NATURAL", diag_pivot_thresh=0)
    report("incomplete LU (fill 5, drop 1e-4)", ilu.solve)

    print("\n| preconditioner | size | iterations | max abs error |\n|---|---|---|---|")
    for name, size, k, err in results:
        print(f"| {name} | {size} | {k} | {err:.1e} |")

    scaled = sp.diags(1 / np.sqrt(dg)) @ a @ sp.diags(1 / np.sqrt(dg))
    w, v = sla.eigsh(scaled.tocsc(), k=3, sigma=0, which="LM")
    top = sla.eigsh(scaled, k=1, which="LA")[0][0]
    print(f"\nJacobi-scaled spectrum: smallest {', '.join(f'{e:.2e}' for e in w)}, largest {top:.2f}")
    for j in range(3):
        m = v[:, j] ** 2
        print(f"  mode {j}: mass per frame {[round(float(m[t == q].sum()), 3) for q in range(s['frames'])]}, "
              f"on unknowns {m[unknown].sum():.3f}")

    print("\nJacobi PCG: mean |x - x_exact| over the current frame's unknowns")
    err = lambda xk: abs(xk - exact)[current & unknown].mean()

    def every_40(k, xk):
        if k % 40 == 0:
            print(f"  iteration {k}: {err(xk):.2e}")

    xk, k = pcg(a, b, x0, lambda r: r / dg, each=every_40)
    print(f"  iteration {k} (converged): {err(xk):.2e}")


def profile(path):
    import re
    row = re.compile(r"matting block \d+: .* windows (\d+), iterations (\d+), unknown ([\d.]+)")
    rows = np.array([[float(g) for g in m.groups()] for m in map(row.match, open(path)) if m])
    w, it, u = rows[:, 0], rows[:, 1], rows[:, 2]
    work = (w * it).sum()
    print(f"{len(rows)} blocks\n| unknown fraction | blocks | mean iterations | mean windows | share of work |")
    print("|---|---|---|---|---|")
    for lo, hi in [(0, 0.3), (0.3, 0.5), (0.5, 0.7), (0.7, 0.9), (0.9, 1.01)]:
        s = (u >= lo) & (u < hi)
        if s.any():
            print(f"| [{lo}, {min(hi, 1)}{']' if hi > 1 else ')'} | {s.sum()} | {it[s].mean():.0f} | {w[s].mean():.0f} | "
                  f"{(w[s] * it[s]).sum() / work:.2f} |")


def cuda_profile(path):
    import re
    row = re.compile(r"matting block \d+: rect \d+x\d+, context (\d+)x(\d+), windows (\d+), iterations (\d+), us ([\d.]+)")
    rows = np.array([[float(g) for g in m.groups()] for m in map(row.match, open(path)) if m])
    ew, eh, w, it, us = rows.T
    nvars = 3 * ew * eh
    s = it >= 20
    per = us[s] / it[s]
    x = np.c_[np.ones(s.sum()), w[s], nvars[s]]
    c, *_ = np.linalg.lstsq(x, per, rcond=None)
    r2 = 1 - ((per - x @ c) ** 2).sum() / ((per - per.mean()) ** 2).sum()
    print(f"{len(rows)} blocks, {s.sum()} with >= 20 iterations")
    print(f"us per iteration = {c[0]:.2f} + {c[1] * 1e3:.1f} ns x windows + {c[2] * 1e3:.1f} ns x variables (R^2 {r2:.3f})")
    print("| windows | blocks | us per iteration (median) | ns per window and iteration (median) |")
    print("|---|---|---|---|")
    for lo, hi in [(0, 1000), (1000, 2000), (2000, 4000), (4000, 6000), (6000, 10000)]:
        q = s & (w >= lo) & (w < hi)
        if q.any():
            print(f"| {lo}-{hi} | {q.sum()} | {np.median(us[q] / it[q]):.1f} | {np.median(us[q] / it[q] / w[q]) * 1e3:.1f} |")


if __name__ == "__main__":
    mode, path = (sys.argv[1], sys.argv[2]) if len(sys.argv) > 2 else ("", sys.argv[1] if len(sys.argv) > 1 else "")
    if not path or mode not in ("", "--profile", "--cuda-profile"):
        print("usage: cg_study.py DUMP_FILE | --profile FILE | --cuda-profile FILE", file=sys.stderr)
        sys.exit(2)
    try:
        {"--profile": profile, "--cuda-profile": cuda_profile}.get(mode, main)(path)
    except (OSError, ValueError, IndexError) as e:  # unreadable, or not the file the mode reads
        print(f"cg_study.py: {path}: not a readable {mode or 'T3D_MATTING_DUMP'} file ({e})", file=sys.stderr)
        sys.exit(3)
