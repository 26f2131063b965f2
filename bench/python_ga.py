"""Per-individual pure-Python GA and Q: the same algorithm as cpp/grasp/ga.cpp and
cpp/grasp/quality.cpp, one Python call of Q per individual, no NumPy in the loop.

This is the "straightforward" Python planner the C++ is compared with in the paper's
spirit: the GA loop is the C++ loop line by line (same operators, rates, selection,
elitism, early exits in Q), with Python's random module as the generator.
"""

from __future__ import annotations

import bisect
import math
import random


class PythonQuality:
    """Q(s) for one individual s = (s0, s1, s2, s3), with the C++ early exits."""

    def __init__(self, points, normals, centroid, rho, tip_radii, force_limit=1.0, eps=1e-9, segment_fits=None):
        self.px = [float(p[0]) for p in points]
        self.py = [float(p[1]) for p in points]
        self.nx = [float(n[0]) for n in normals]
        self.ny = [float(n[1]) for n in normals]
        self.n = len(self.px)
        self.cx, self.cy = float(centroid[0]), float(centroid[1])
        self.rho = [[float(v) for v in row] for row in rho]
        r = [float(v) for v in tip_radii]
        self.rr2 = [[(r[i] + r[j]) * (r[i] + r[j]) for j in range(4)] for i in range(4)]
        self.limit = float(force_limit)
        self.eps = float(eps)
        d = [math.hypot(x - self.cx, y - self.cy) for x, y in zip(self.px, self.py)]
        self.L, self.l = max(d), min(d)
        self.in_range = [[k for k in range(self.n) if self.rho[f][k] < 1.0] for f in range(4)]
        self.fits = ([[True] * self.n for _ in range(4)] if segment_fits is None
                     else [[bool(v) for v in row] for row in segment_fits])

    @classmethod
    def from_numpy_quality(cls, nq):
        """The same inputs as a numpy_ga.NumpyQuality (rho at the samples from the C++)."""
        return cls(nq.points.tolist(), nq.normals.tolist(), (nq.cx, nq.cy), nq.rho.tolist(),
                   nq.tip_radii.tolist(), nq.force_limit, nq.eps, nq.segment_fits.tolist())

    def __call__(self, s):
        n = self.n
        PX, PY, NX, NY = self.px, self.py, self.nx, self.ny
        ks, k1s, ts, xs, ys = [], [], [], [], []
        for si in s:
            if not (0.0 <= si < 1.0):
                si -= math.trunc(si)
                if si < 0.0:
                    si += 1.0
                if si >= 1.0:
                    si -= 1.0
            x = si * n
            k = int(x)
            t = x - k
            if k >= n:
                k = 0
            k1 = 0 if k + 1 == n else k + 1
            ks.append(k)
            k1s.append(k1)
            ts.append(t)
            xs.append((1.0 - t) * PX[k] + t * PX[k1])
            ys.append((1.0 - t) * PY[k] + t * PY[k1])
        # g5: each fingertip fits where it touches, no two overlap
        rr2, fits = self.rr2, self.fits
        for i in range(4):
            if not fits[i][ks[i]]:
                return 0.0
            for j in range(i + 1, 4):
                dx = xs[i] - xs[j]
                dy = ys[i] - ys[j]
                if dx * dx + dy * dy < rr2[i][j]:
                    return 0.0
        # g4
        g4 = 0.0
        for i in range(4):
            t = ts[i]
            rho = (1.0 - t) * self.rho[i][ks[i]] + t * self.rho[i][k1s[i]]
            if not rho < 1.0:
                return 0.0
            g4 += 1.0 - rho
        g4 *= 0.25
        # u
        ux, uy = [0.0] * 4, [0.0] * 4
        sum_v = 0.0
        for i in range(4):
            vx = xs[i] - self.cx
            vy = ys[i] - self.cy
            ln = math.sqrt(vx * vx + vy * vy)
            if ln < 1e-12:
                return 0.0
            ux[i] = vx / ln
            uy[i] = vy / ln
            sum_v += ln
        # g1 (paper model)
        a, b = ux[1], ux[2] + ux[3]
        c, d = uy[1], uy[2] + uy[3]
        det = a * d - b * c
        if abs(det) < 1e-12:
            return 0.0
        rx, ry = -ux[0], -uy[0]
        m1 = (rx * d - b * ry) / det
        m2 = (a * ry - c * rx) / det
        if not (m1 >= 0.0 and m2 >= 0.0 and m1 <= self.limit and m2 <= self.limit):
            return 0.0
        # g2
        g2 = 1.0
        for i in range(4):
            t = ts[i]
            nx = (1.0 - t) * NX[ks[i]] + t * NX[k1s[i]]
            ny = (1.0 - t) * NY[ks[i]] + t * NY[k1s[i]]
            ln = math.sqrt(nx * nx + ny * ny)
            cp = (ux[i] * nx + uy[i] * ny) / ln if ln > 0 else ux[i] * NX[ks[i]] + uy[i] * NY[ks[i]]
            if cp < g2:
                g2 = cp
        if g2 <= 0.0:
            return 0.0
        a2 = abs(m2 - 0.5)
        g1 = math.exp(-(abs(m1 - 0.5) + a2 + a2))
        g3 = (4.0 * self.L - sum_v + self.eps) / (4.0 * (self.L - self.l) + self.eps)
        g3 = 0.0 if g3 < 0.0 else (1.0 if g3 > 1.0 else g3)
        return g1 * g2 * g3 * g4


def _wrap01(s):
    s -= math.trunc(s)
    if s < 0.0:
        s += 1.0
    if s >= 1.0:
        s -= 1.0
    return s


def _pdiff(a, b):
    d = a - b
    d -= math.trunc(d)
    if d >= 0.5:
        d -= 1.0
    if d < -0.5:
        d += 1.0
    return d


class PythonGA:
    """cpp/grasp/ga.cpp's run loop, per individual, in Python."""

    @classmethod
    def from_config(cls, ga, **overrides):
        """The same settings as a vgrasp.GAConfig (the C++ defaults unless changed)."""
        kw = dict(population=ga.population, generations=ga.generations,
                  rates=(ga.rate_replication, ga.rate_crossover, ga.rate_mutation, ga.rate_interpolation,
                         ga.rate_extrapolation),
                  sigma=ga.mutation_sigma, beta=ga.extrapolation_beta, elitism=ga.elitism)
        kw.update(overrides)
        return cls(**kw)

    def __init__(self, population=200, generations=100, rates=(0.10, 0.30, 0.30, 0.15, 0.15), sigma=0.02,
                 beta=0.5, elitism=True):
        self.P = population
        self.generations = generations
        tot = float(sum(rates))
        acc, self.op_cum = 0.0, []
        for r in rates:
            acc += r / tot
            self.op_cum.append(acc)
        self.op_cum[4] = 1.0
        self.sigma, self.beta, self.elitism = sigma, beta, elitism

    def run(self, q, seed=1):
        rng = random.Random(seed)
        uniform, gauss = rng.random, rng.gauss
        P, n, sigma, beta, op_cum = self.P, q.n, self.sigma, self.beta, self.op_cum
        wrap, pdiff = _wrap01, _pdiff

        def individual():
            s = []
            for i in range(4):
                allowed = q.in_range[i]
                if allowed:
                    k = allowed[int(uniform() * len(allowed))]
                    s.append(wrap((k + uniform() - 0.5) / n))
                else:
                    s.append(uniform())
            return s

        pop = [individual() for _ in range(P)]
        fit = [q(s) for s in pop]
        evaluations = P
        for _ in range(self.generations):
            cum, acc = [], 0.0
            for f in fit:
                acc += f
                cum.append(acc)
            total = acc

            def select(cum=cum, total=total):
                if not total > 0:
                    return int(uniform() * P)
                return min(bisect.bisect_right(cum, uniform() * total), P - 1)

            nxt, nfit = [], []
            if self.elitism:
                b = max(range(P), key=fit.__getitem__)
                nxt.append(pop[b])
                nfit.append(fit[b])
            while len(nxt) < P:
                u = uniform()
                op = 0
                while op < 4 and u >= op_cum[op]:
                    op += 1
                if op == 0:
                    a = select()
                    nxt.append(pop[a])
                    nfit.append(fit[a])
                    continue
                if op == 1:
                    a, b = select(), select()
                    p = int(uniform() * 3)
                    A, B = pop[a], pop[b]
                    c1 = [A[i] if i <= p else B[i] for i in range(4)]
                    c2 = [B[i] if i <= p else A[i] for i in range(4)]
                    nxt.append(c1)
                    nfit.append(q(c1))
                    evaluations += 1
                    if len(nxt) < P:
                        nxt.append(c2)
                        nfit.append(q(c2))
                        evaluations += 1
                    continue
                if op == 2:
                    A = pop[select()]
                    c = [wrap(x + sigma * gauss(0.0, 1.0)) for x in A]
                elif op == 3:
                    A, B = pop[select()], pop[select()]
                    c = [wrap(y + 0.5 * pdiff(x, y)) for x, y in zip(A, B)]
                else:
                    a, b = select(), select()
                    if fit[a] == fit[b]:
                        c = [wrap(x + sigma * gauss(0.0, 1.0)) for x in pop[a]]
                    else:
                        if fit[a] < fit[b]:
                            a, b = b, a
                        c = [wrap(x + beta * pdiff(x, y)) for x, y in zip(pop[a], pop[b])]
                nxt.append(c)
                nfit.append(q(c))
                evaluations += 1
            pop, fit = nxt, nfit
        b = max(range(P), key=fit.__getitem__)
        return {"best_s": tuple(pop[b]), "best_q": fit[b], "evaluations": evaluations}
