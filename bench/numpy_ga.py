"""NumPy baseline of vgrasp's grasp planner: the same quality function Q and the same GA.

This is the strongest fair NumPy version we could write of what cpp/grasp/quality.cpp
and cpp/grasp/ga.cpp do (docs/design-decisions.md, "Quality" and "Genetic algorithm"):

* Q is evaluated for a whole population in one call, no Python loop over individuals;
  the C++ early exits become masks. Arrays are (finger, individual), so that the
  reductions over the four fingers are row operations.
* One GA generation is a fixed number of array operations on the whole population:
  the random numbers that do not depend on fitness (operators, crossover points,
  Gaussian steps, the uniforms behind parent selection) are drawn for the whole run at
  once; per generation, parents are selected in one searchsorted call, every
  operator's child is built with masks, and Q of all new children is one call.

Definitions, as in the C++ (image pixels throughout):
  alpha(s), normals and rho interpolate linearly between the contour samples (sample k
  sits at s = k / N); normals are renormalised after interpolation; rho at the samples
  comes from the C++ range table (Finger.range_ratio), precomputed once per contour.
  g5: 0 if |p_i - p_j| < r_i + r_j for any pair, or (the C++'s fingertip-fit test,
      [quality] fingertip_fit) if a fingertip does not fit on the segment it touches;
      the per-segment fit table is read from the C++ once per contour.
  g4: mean(1 - rho_i) if every rho_i < 1, else 0.
  g1: m1 u1 + m2 (u2 + u3) = -u0 (m0 = 1, m2 = m3); feasible iff m1, m2 in [0, limit];
      |det| < 1e-12 gives 0; g1 = exp(-(|m1 - .5| + |m2 - .5| + |m3 - .5|)).
  g2: max(0, min_i u_i . n_i) (u_i = (p_i - c)/|p_i - c|, n_i outward).
  g3: clip((4L - sum|v_i| + eps) / (4(L - l) + eps), 0, 1), L, l the largest and smallest
      distance from c to the samples.
GA: replication .10, crossover .30 (point p in {0,1,2}, two children), mutation .30
(sigma .02 on all four genes), interpolation .15 (periodic midpoint), extrapolation .15
(x + beta periodic_diff(x, y), beta .5, x the fitter; equal fitness -> mutation of x);
fitness-proportional selection (uniform when all fitness is zero), elitism, initial
genes drawn from the contour samples inside each finger's range.

The random stream is NumPy's (PCG64), not the C++ xoshiro256**, and the draws are made
in blocks rather than per child, so runs are statistically equivalent to the C++ GA's
(same mean best Q, evaluations and operator counts over many seeds), not identical.
Fitness-proportional selection is inverse-CDF sampling here (cumsum + searchsorted, the
vectorisable way); the C++ draws the same distribution from Walker's alias table.

Run this file to self-check Q against vgrasp.GraspQuality:  python3 bench/numpy_ga.py
"""

from __future__ import annotations

import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

# Operator indices, in the C++ order (GAOperator).
REPLICATION, CROSSOVER, MUTATION, INTERPOLATION, EXTRAPOLATION = range(5)
OPERATOR_NAMES = ("replication", "crossover", "mutation", "interpolation", "extrapolation")

# The six finger pairs of g5.
_PI = np.array([0, 0, 0, 1, 1, 2])
_PJ = np.array([1, 2, 3, 2, 3, 3])


def import_vgrasp():
    """Imports the installed vgrasp (scripts/setup.sh installs it into .venv)."""
    try:
        import vgrasp  # noqa: F401
    except ImportError as e:
        raise SystemExit(f"bench: cannot import vgrasp ({e}); run scripts/setup.sh, "
                         "then .venv/bin/python bench/...") from e
    return sys.modules["vgrasp"]


# --------------------------------------------------------------------------- periodic

def wrap01(s):
    """Wraps into [0, 1) as vgrasp's wrap01 (truncate, then fix the sign and s == 1)."""
    s = s - np.trunc(s)
    s = np.where(s < 0.0, s + 1.0, s)
    return np.where(s >= 1.0, s - 1.0, s)


def wrap01_small(s):
    """wrap01 for values in (-1, 2), as every GA operator produces (sigma .02 steps); the
    same values as wrap01 (s - floor(s) is s + 1 below 0 and s - 1 from 1 on)."""
    r = s - np.floor(s)
    r[r >= 1.0] = 0.0  # a tiny negative s rounds to 1.0: wrap01 gives 0 there too
    return r


def periodic_diff(a, b):
    """Shortest signed difference a - b on the unit circle, in [-0.5, 0.5), for a, b in [0, 1):
    d - floor(d + 1/2), which is vgrasp's periodic_diff (d - 1 from 1/2 on, d + 1 below
    -1/2) except where d + 1/2 rounds up to 1 (d within 2^-54 of 1/2, antipodal genes, where
    either midpoint will do)."""
    d = a - b
    d -= np.floor(d + 0.5)
    return d


# --------------------------------------------------------------------------- quality

class NumpyQuality:
    """Q = g1 g2 g3 g4 g5 for a whole population at once.

    points, normals: N x 2 contour samples and outward unit normals; centroid: (x, y);
    rho: 4 x N range ratio of each finger at each sample; tip_radii: 4; force_limit: the
    largest m as a ratio to the thumb's force; eps: g3's guard; segment_fits: optional
    4 x N booleans, finger f's fingertip fits on the segment from sample k to k + 1 (the
    C++ g5's fingertip-fit test, [quality] fingertip_fit: fits at both samples); None
    when that test is off.

    Layout: internally everything is (finger, individual), so that per-finger quantities
    are contiguous rows and the reductions over the four fingers are row operations (a
    reduction along a short trailing axis costs NumPy several times more). One table
    holds x, y, nx, ny and rho of each finger's samples, padded with samples 0 and 1 so
    that k + 1 needs no wrap: interpolating all five is two gathers."""

    def __init__(self, points, normals, centroid, rho, tip_radii, force_limit=1.0, eps=1e-9, segment_fits=None):
        P = np.ascontiguousarray(points, dtype=float)
        Nn = np.ascontiguousarray(normals, dtype=float)
        self.n = n = P.shape[0]
        if n < 3 or Nn.shape != P.shape:
            raise ValueError("expected N x 2 points and normals, N >= 3")
        rho = np.ascontiguousarray(rho, dtype=float)
        if rho.shape != (4, n):
            raise ValueError("expected rho of shape 4 x N")
        self.points, self.normals, self.rho = P, Nn, rho
        self.cx, self.cy = float(centroid[0]), float(centroid[1])
        T = np.empty((5, 4, n + 2))
        for f in range(4):
            for ch, col in enumerate((P[:, 0], P[:, 1], Nn[:, 0], Nn[:, 1], rho[f])):
                T[ch, f, :n] = col
                T[ch, f, n:] = col[:2]  # sample N is sample 0: k = N (s*N rounding up) gives alpha(0)
        self.table = T.reshape(5, 4 * (n + 2))
        self.finger_offset = (np.arange(4) * (n + 2))[:, None]
        self.centre = np.array([self.cx, self.cy])[:, None, None]
        self.tip_radii = r = np.asarray(tip_radii, dtype=float)
        rr = r[_PI] + r[_PJ]
        self.rr2 = (rr * rr)[:, None]
        self.force_limit = float(force_limit)
        self.eps = float(eps)
        d = np.sqrt((P[:, 0] - self.cx) ** 2 + (P[:, 1] - self.cy) ** 2)
        self.L, self.l = float(d.max()), float(d.min())
        self.g3_num0 = 4.0 * self.L + self.eps
        self.g3_den = 4.0 * (self.L - self.l) + self.eps
        self.in_range = [np.flatnonzero(rho[f] < 1.0) for f in range(4)]
        fits = np.ones((4, n), dtype=bool) if segment_fits is None else np.asarray(segment_fits, dtype=bool)
        if fits.shape != (4, n):
            raise ValueError("expected segment_fits of shape 4 x N")
        self.segment_fits = fits
        F = np.empty((4, n + 2), dtype=bool)
        F[:, :n] = fits
        F[:, n:] = fits[:, :2]  # k = N is segment 0, as the C++ locate() makes it
        self.fit_flat = F.reshape(-1)

    @classmethod
    def from_vgrasp(cls, contour, hand, quality=None, eps=None):
        """Builds the arrays from a vgrasp.Contour and vgrasp.Hand, as GraspQuality
        precomputes them: rho at every sample from the C++ range table
        (finger.range_ratio), and, where the build has the fingertip-fit test, whether
        each finger's fingertip fits on each segment (GraspEvaluation.tip_fits at the
        segment's middle, s = (k + 1/2) / N; the C++ reads it off a distance transform of
        the rasterised outline). `quality`: the vgrasp.GraspQuality to read the fits from
        (default: GraspQuality(contour, hand) with the default [quality] settings)."""
        vgrasp = sys.modules["vgrasp"]
        pts = np.asarray(contour.points, dtype=float)
        n = pts.shape[0]
        fingers = hand.fingers
        rho = np.array([[f.range_ratio((float(x), float(y))) for x, y in pts] for f in fingers])
        if quality is None:
            quality = vgrasp.GraspQuality(contour, hand)
        fits = None
        if hasattr(vgrasp.GraspEvaluation, "tip_fits"):
            fits = np.array([quality.evaluate(((k + 0.5) / n,) * 4).tip_fits for k in range(n)], dtype=bool).T
        if eps is None:
            eps = 1e-9
        return cls(pts, contour.normals, contour.centroid, rho, [f.tip_radius for f in fingers],
                   hand.force_limit, eps, fits)

    def __call__(self, s):
        """Q of each row of s (M x 4, any real values; wrapped into [0, 1))."""
        s = np.asarray(s, dtype=float)
        if s.ndim == 1:
            return self(s[None, :])[0]
        if not (np.all(s >= 0.0) and np.all(s < 1.0)):
            s = wrap01(s)
        with np.errstate(invalid="ignore", divide="ignore"):
            return self.eval_t(np.ascontiguousarray(s.T))

    def eval_t(self, sT):
        """Q of each column of sT (4 x M, every value in [0, 1)). Callers silence NumPy's
        floating-point warnings (infeasible individuals may divide by zero; they are masked)."""
        x = sT * self.n
        k = x.astype(np.intp)                 # s >= 0: truncation is floor
        t = x - k
        kf = k + self.finger_offset
        G = self.table.take(kf, axis=1)       # (5, 4, M): x, y, nx, ny, rho at sample k
        G *= 1.0 - t
        G1 = self.table.take(kf + 1, axis=1)  # ... and at sample k + 1
        G1 *= t
        G += G1                               # (1 - t) a_k + t a_k+1, as the C++
        p = G[0:2]
        # g5: fingertips must not overlap (and each must fit where it touches: below)
        D = p[:, _PI] - p[:, _PJ]
        D *= D
        bad = (D[0] + D[1] < self.rr2).any(axis=0)
        # u_i, |v_i|
        v = p - self.centre
        ln = np.sqrt(v[0] * v[0] + v[1] * v[1])
        v /= ln
        ux, uy = v[0], v[1]
        sum_v = ln.sum(axis=0)
        # g2: normals interpolated and renormalised
        nx, ny = G[2], G[3]
        nl = np.sqrt(nx * nx + ny * ny)
        cos_psi = (ux * nx + uy * ny) / nl
        if not (nl > 0).all():  # degenerate interpolation: the C++ takes sample k's normal
            k0 = self.table.take(kf, axis=1)
            cos_psi = np.where(nl > 0, cos_psi, ux * k0[2] + uy * k0[3])
        g2 = np.minimum(cos_psi.min(axis=0), 1.0)
        # per contact: inside the finger's range (g4), away from the centroid, and
        # g2 > 0 (every cos psi_i > 0); NaN compares False
        rho = G[4]
        ok = (rho < 1.0) & (ln >= 1e-12) & (cos_psi > 0.0) & self.fit_flat.take(kf)  # (and the fingertip fits: g5)
        bad |= ~ok.all(axis=0)
        g4 = 0.25 * (1.0 - rho).sum(axis=0)
        # g1: m1 u1 + m2 (u2 + u3) = -u0, m2 = m3; singular below 1e-12
        a, c = ux[1], uy[1]
        b = ux[2] + ux[3]
        d = uy[2] + uy[3]
        det = a * d - b * c
        rx, ry = -ux[0], -uy[0]
        m1 = (rx * d - b * ry) / det
        m2 = (a * ry - c * rx) / det
        bad |= ~((np.abs(det) >= 1e-12) & (np.minimum(m1, m2) >= 0.0) & (np.maximum(m1, m2) <= self.force_limit))
        a2 = np.abs(m2 - 0.5)
        g1 = np.exp(-(np.abs(m1 - 0.5) + a2 + a2))
        # g3, clipped to [0, 1]
        g3 = np.minimum(np.maximum((self.g3_num0 - sum_v) / self.g3_den, 0.0), 1.0)
        q = g1 * g2
        q *= g3
        q *= g4
        q[bad] = 0.0
        return q


# --------------------------------------------------------------------------- GA

class NumpyGA:
    """The GA of cpp/grasp/ga.cpp, one vectorised step per generation (population kept
    as a 4 x P array, genes in rows)."""

    @classmethod
    def from_config(cls, ga, **overrides):
        """The same settings as a vgrasp.GAConfig (the C++ defaults unless changed)."""
        kw = dict(population=ga.population, generations=ga.generations,
                  rates=(ga.rate_replication, ga.rate_crossover, ga.rate_mutation, ga.rate_interpolation,
                         ga.rate_extrapolation),
                  sigma=ga.mutation_sigma, sigma_final=ga.mutation_sigma_final, beta=ga.extrapolation_beta,
                  elitism=ga.elitism)
        kw.update(overrides)
        return cls(**kw)

    def __init__(self, population=200, generations=100, rates=(0.10, 0.30, 0.30, 0.15, 0.15), sigma=0.02,
                 sigma_final=None,
                 beta=0.5, elitism=True, init="range"):
        if population < 2:
            raise ValueError("population: at least 2")
        self.P = int(population)
        self.generations = int(generations)
        r = np.asarray(rates, dtype=float)
        self.op_cum = np.cumsum(r / r.sum())[:4]  # draw_operator: count of op_cum[0..3] <= u
        self.sigma = float(sigma)
        # geometric step-size schedule, as the C++ (sigma_final None: constant)
        self.sigma_final = float(sigma if sigma_final is None else sigma_final)
        self.beta = float(beta)
        self.elitism = bool(elitism)
        self.init = init
        self.rows = np.arange(4)[:, None]

    def initial_population(self, q, rng):
        pop = np.empty((4, self.P))
        for i in range(4):
            allowed = q.in_range[i]
            if self.init == "range" and allowed.size:
                k = allowed[rng.integers(0, allowed.size, self.P)]
                pop[i] = wrap01((k + rng.random(self.P) - 0.5) / q.n)
            else:
                pop[i] = rng.random(self.P)
        return pop

    def run(self, q, seed=1):
        """Returns dict(best_s, best_q, evaluations, history_best, history_mean, operator_counts)."""
        with np.errstate(invalid="ignore", divide="ignore"):
            return self._run(q, seed)

    def _run(self, q, seed):
        rng = np.random.default_rng(seed)
        P = self.P
        slots = P - 1 if self.elitism else P
        pop = self.initial_population(q, rng)
        fit = q.eval_t(pop)
        evaluations = P
        fits = [fit]
        sigma, beta, rows, G = self.sigma, self.beta, self.rows, self.generations
        # --- the random numbers that do not depend on fitness, for every generation at
        # once: `slots` operators per generation is an upper bound (each makes at least one
        # child); per operator two parent draws, a crossover point and four normal steps.
        U = rng.random((G, 3 * slots))
        Z = rng.standard_normal((G, 4, slots))
        OPS = np.searchsorted(self.op_cum, rng.random((G, slots)), side="right")
        XO = OPS == CROSSOVER
        ENDS = np.cumsum(XO + 1, axis=1)
        N_OPS = np.count_nonzero(ENDS < slots, axis=1) + 1  # the first op whose children fill the slots
        REP = OPS == REPLICATION
        for g in range(G):
            n_ops = int(N_OPS[g])
            ops = OPS[g, :n_ops]
            xo = XO[g, :n_ops]
            u = U[g]
            cum = np.cumsum(fit)
            total = cum[-1]
            if total > 0:
                ab = np.searchsorted(cum, u[:2 * n_ops] * total, side="right")
                np.minimum(ab, P - 1, out=ab)
            else:  # every fitness zero: uniform, as Rng::below
                ab = (u[:2 * n_ops] * P).astype(np.intp)
            ia, ib = ab[:n_ops], ab[n_ops:]
            A, B = pop.take(ia, axis=1), pop.take(ib, axis=1)
            fa, fb = fit.take(ia), fit.take(ib)
            first = rows <= (u[2 * slots:2 * slots + n_ops] * 3.0).astype(np.intp)  # point p: genes 0..p from A
            # --- every operator's child (unwrapped), one pick per column, one wrap
            cross1 = np.where(first, A, B)
            sg = sigma * (self.sigma_final / sigma) ** (g / (G - 1)) if G > 1 else sigma
            mut = A + sg * Z[g, :, :n_ops]
            d_ab = periodic_diff(A, B)
            inter = B + 0.5 * d_ab
            # extrapolation from the fitter x: A + beta (A - B), or B + beta (B - A)
            extra = np.where(fa < fb, B - beta * d_ab, A + beta * d_ab)
            code = np.where((ops == EXTRAPOLATION) & (fa == fb), MUTATION, ops)
            child = wrap01_small(np.choose(code, (A, cross1, mut, inter, extra)))
            # --- the population: elite, replicated parents (fitness known), then the new
            # children, crossover second children last (in draw order, so that when the
            # last operator is a crossover that does not fit, its second child is the one
            # dropped, as in the C++).
            rep = REP[g, :n_ops]
            fresh = ~rep
            second = np.where(first.compress(xo, axis=1), B.compress(xo, axis=1), A.compress(xo, axis=1))
            new = np.concatenate((child.compress(fresh, axis=1), second), axis=1)
            n_rep = int(np.count_nonzero(rep))
            n_new = slots - n_rep
            if new.shape[1] > n_new:
                new = new[:, :n_new]
            new_fit = q.eval_t(new)
            evaluations += n_new
            if self.elitism:
                b = int(fit.argmax())
                pop = np.concatenate((pop[:, b:b + 1], child.compress(rep, axis=1), new), axis=1)
                fit = np.concatenate((fit[b:b + 1], fa.compress(rep), new_fit))
            else:
                pop = np.concatenate((child.compress(rep, axis=1), new), axis=1)
                fit = np.concatenate((fa.compress(rep), new_fit))
            fits.append(fit)
        # as the C++: the operator drawn (an extrapolation falling back to mutation counts as drawn)
        op_counts = np.bincount(OPS[np.arange(slots)[None, :] < N_OPS[:, None]], minlength=5)
        F = np.array(fits)
        b = int(fit.argmax())
        return {
            "best_s": tuple(float(v) for v in pop[:, b]),
            "best_q": float(fit[b]),
            "evaluations": evaluations,
            "history_best": F.max(axis=1).tolist(),
            "history_mean": F.mean(axis=1).tolist(),
            "operator_counts": dict(zip(OPERATOR_NAMES, (int(v) for v in op_counts))),
        }


# --------------------------------------------------------------------------- self-check

def random_in_range(q, m, rng):
    """m individuals whose every gene lies near a contour sample inside its finger's range."""
    s = np.empty((m, 4))
    for i in range(4):
        allowed = q.in_range[i]
        k = allowed[rng.integers(0, allowed.size, m)]
        s[:, i] = wrap01((k + rng.random(m) - 0.5) / q.n)
    return s


def self_check(vgrasp, names=None, samples=2000, tol=1e-9, verbose=True):
    """numpy Q == C++ GraspQuality(contour, hand)(s) within tol on `samples` random in-range
    s per object (and on as many uniform s), on the paper's objects. Returns the worst error;
    raises AssertionError on a mismatch."""
    names = list(names or vgrasp.object_names())
    planner = vgrasp.Planner()
    hand = vgrasp.Hand.for_image(640, 480)
    rng = np.random.default_rng(12345)
    worst = 0.0
    for name in names:
        image, _outline, centroid = vgrasp.render_paper_object(name)
        contour = planner.analyse(image, centroid)
        cq = vgrasp.GraspQuality(contour, hand)
        nq = NumpyQuality.from_vgrasp(contour, hand, cq)
        for f in range(4):
            assert list(nq.in_range[f]) == list(cq.samples_in_range(f)), f"{name}: finger {f} in-range samples differ"
        assert abs(nq.L - contour.max_radius) < 1e-9 and abs(nq.l - contour.min_radius) < 1e-9, f"{name}: L, l differ"
        s = np.concatenate((random_in_range(nq, samples, rng), rng.random((samples, 4))))
        q_np = nq(s)
        q_cpp = np.array([cq(tuple(row)) for row in s.tolist()])
        err = np.abs(q_np - q_cpp)
        bad = np.flatnonzero(err > tol)
        nz = int(np.count_nonzero(q_cpp[:samples] > 0))
        if verbose:
            print(f"  {name:10s} N={nq.n:4d}  in-range s: {nz:4d}/{samples} with Q > 0, "
                  f"max |Q_np - Q_cpp| = {err.max():.2e}")
        if bad.size:
            i = int(bad[0])
            ev = cq.evaluate(tuple(s[i]))
            raise AssertionError(f"{name}: numpy Q {q_np[i]!r} != C++ Q {q_cpp[i]!r} at s = {tuple(s[i])} "
                                 f"(C++ g = {ev.g}); {bad.size} mismatches")
        assert nz > samples // 20, f"{name}: too few feasible samples ({nz}) for a meaningful check"
        worst = max(worst, float(err.max()))
    return worst


def main():
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    vgrasp = import_vgrasp()
    print("self-check: numpy Q vs vgrasp.GraspQuality on 2000 random in-range s (+ 2000 uniform s) per object")
    worst = self_check(vgrasp)
    print(f"self-check passed: worst |difference| {worst:.2e} (tolerance 1e-9)")
    # A quick GA demonstration on one object.
    image, _o, centroid = vgrasp.render_paper_object("cross")
    contour = vgrasp.Planner().analyse(image, centroid)
    hand = vgrasp.Hand.for_image(640, 480)
    nq = NumpyQuality.from_vgrasp(contour, hand)
    t = time.perf_counter()
    r = NumpyGA().run(nq, seed=1)
    t = time.perf_counter() - t
    cr = vgrasp.GeneticAlgorithm().run(vgrasp.GraspQuality(contour, hand), seed=1)
    print(f"cross: numpy GA best Q {r['best_q']:.4f} ({r['evaluations']} evaluations, {t * 1e3:.1f} ms); "
          f"C++ GA best Q {cr.best_q:.4f} ({cr.evaluations} evaluations)")


if __name__ == "__main__":
    main()
