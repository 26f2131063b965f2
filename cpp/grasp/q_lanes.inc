// q_fast for W grasps at once, one per lane: included by quality.cpp once per instruction
// set, inside a namespace compiled for it that defines the lane width W, the vector D of W
// doubles, the lane mask M and these operations on them (each lane's IEEE result, no fused
// multiply-add):
//   set1, add, sub, mul, div, sqrtv, minv (as minpd: a where a < b, else b), absv, neg;
//   lt, le, ge, gt (ordered), nlt (not less than, true for a NaN) -> M;
//   mor, mand, mnot, none() -> M, bits(M) (lane j's bit j), blend(m, a, b) (a where m, else b);
//   load(const double*), store(double*, D);
//   locate(s, i, n, k, t): lane j's gene i times n, truncated into k[j], the rest in t;
//   load_pairs<S>(tab, k, first, second): lane j's tab[S k[j]] and tab[S k[j] + 1].
// The kernel does q_fast's products, sums, quotients and square roots in the same order and
// its comparisons (an early exit of q_fast is a lane marked bad), with the same libm exp per
// lane, so its values are q_fast's to the bit. It evaluates nothing and returns false when
// some gene lies outside [0, 1) or is not finite (q_fast wraps those).

inline bool all(M m) { return bits(m) == (1 << W) - 1; }

template <class Contacts>
bool q_lanes(const LaneTables& T, const GraspParams* s, double* q, Contacts* out) {
  const D one = set1(1.0), zero = set1(0.0);
  {
    M outside = none();  // the 4 W genes, W at a time
    for (std::size_t c = 0; c < 4; ++c) {
      const D x = load(s[0].data() + c * W);
      outside = mor(outside, mnot(mand(ge(x, zero), lt(x, one))));
    }
    if (bits(outside) != 0) return false;
  }
  alignas(64) int k[4][W];
  D t[4], omt[4];
  for (std::size_t i = 0; i < 4; ++i) {
    locate(s, i, set1(T.n), k[i], t[i]);
    omt[i] = sub(one, t[i]);
  }
  auto give_zero = [q]() {
    for (std::size_t j = 0; j < W; ++j) q[j] = 0.0;
    return true;
  };
  // g4 and the tabulated part of g5: every contact inside its finger's range, and the
  // fingertip fits at both ends of its segment (the rho table holds +inf at the segments
  // where it does not, and any interpolation of +inf is +inf or NaN: not below 1).
  M bad = none();
  D g4 = zero;
  for (std::size_t i = 0; i < 4; ++i) {
    D at_k, at_k1;
    load_pairs<2>(T.rho[i], k[i], at_k, at_k1);
    const D rho = add(mul(omt[i], at_k), mul(t[i], at_k1));
    bad = mor(bad, nlt(rho, one));
    g4 = add(g4, sub(one, rho));
  }
  if (all(bad)) return give_zero();
  g4 = mul(g4, set1(0.25));
  // Contacts, interpolated between rows k and k + 1 of the (x, y, nx, ny) table (the
  // normals are read where g2 needs them).
  D px[4], py[4];
  for (std::size_t i = 0; i < 4; ++i) {
    D x0, y0, x1, y1;
    load_pairs<4>(T.tp, k[i], x0, y0);
    load_pairs<4>(T.tp + 4, k[i], x1, y1);
    px[i] = add(mul(omt[i], x0), mul(t[i], x1));
    py[i] = add(mul(omt[i], y0), mul(t[i], y1));
  }
  // g5: fingertips must not overlap.
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = i + 1; j < 4; ++j) {
      const D dx = sub(px[i], px[j]), dy = sub(py[i], py[j]);
      bad = mor(bad, lt(add(mul(dx, dx), mul(dy, dy)), set1(T.touch2[i][j])));
    }
  if (all(bad)) return give_zero();
  // g1: unit directions toward the centre of mass, forces in equilibrium (the paper model).
  const D cx = set1(T.cx), cy = set1(T.cy);
  D ux[4], uy[4], sum_v = zero;
  for (std::size_t i = 0; i < 4; ++i) {
    const D vx = sub(px[i], cx), vy = sub(py[i], cy);
    const D len = sqrtv(add(mul(vx, vx), mul(vy, vy)));
    bad = mor(bad, lt(len, set1(1e-12)));
    ux[i] = div(vx, len);
    uy[i] = div(vy, len);
    sum_v = add(sum_v, len);
  }
  const D a = ux[1], b = add(ux[2], ux[3]);
  const D c = uy[1], d = add(uy[2], uy[3]);
  const D det = sub(mul(a, d), mul(b, c));
  bad = mor(bad, lt(absv(det), set1(1e-12)));
  const D rx = neg(ux[0]), ry = neg(uy[0]);
  const D m1 = div(sub(mul(rx, d), mul(b, ry)), det);
  const D m2 = div(sub(mul(a, ry), mul(c, rx)), det);
  const D limit = set1(T.force_limit);
  bad = mor(bad, mnot(mand(mand(ge(m1, zero), ge(m2, zero)), mand(le(m1, limit), le(m2, limit)))));
  if (all(bad)) return give_zero();
  // g2: worst ratio of normal to total force (normal interpolated between samples).
  D g2 = one;
  alignas(64) double st[5][W];
  for (std::size_t i = 0; i < 4; ++i) {
    D nkx, nky, n1x, n1y;  // the normals of rows k and k + 1, interpolated
    load_pairs<4>(T.tp + 2, k[i], nkx, nky);
    load_pairs<4>(T.tp + 6, k[i], n1x, n1y);
    const D nx = add(mul(omt[i], nkx), mul(t[i], n1x)), ny = add(mul(omt[i], nky), mul(t[i], n1y));
    const D len = sqrtv(add(mul(nx, nx), mul(ny, ny)));
    const M has = gt(len, zero);
    D cpsi = div(add(mul(ux[i], nx), mul(uy[i], ny)), len);
    D mx = nx, my = ny;  // the normal kept: the interpolated one, or sample k's where that is zero
    if (!all(has)) {
      cpsi = blend(has, cpsi, add(mul(ux[i], nkx), mul(uy[i], nky)));
      mx = blend(has, nx, nkx);
      my = blend(has, ny, nky);
    }
    g2 = minv(cpsi, g2);  // std::min(g2, c): c where c < g2, else g2
    if (out) {
      store(st[0], px[i]);
      store(st[1], py[i]);
      store(st[2], mx);
      store(st[3], my);
      store(st[4], cpsi);
      for (std::size_t j = 0; j < W; ++j) {
        out[j].p[i] = Vec2(st[0][j], st[1][j]);
        out[j].n[i] = Vec2(st[2][j], st[3][j]);
        out[j].cos_psi[i] = st[4][j];
      }
    }
  }
  bad = mor(bad, le(g2, zero));
  const int bad_bits = bits(bad);
  alignas(64) double vm1[W], vm2[W], vg2[W], vg4[W], vsum[W];
  store(vm1, m1);
  store(vm2, m2);
  store(vg2, g2);
  store(vg4, g4);
  store(vsum, sum_v);
  for (std::size_t j = 0; j < W; ++j) {
    if (bad_bits & (1 << j)) {
      q[j] = 0.0;
      continue;
    }
    const double a2 = std::abs(vm2[j] - 0.5);
    const double g1 = std::exp(-(std::abs(vm1[j] - 0.5) + a2 + a2));
    const double g3 = std::clamp((T.g3_num0 - vsum[j] + T.eps) / T.g3_den, 0.0, 1.0);
    q[j] = g1 * vg2[j] * g3 * vg4[j];
    if (out) out[j].m = {1.0, vm1[j], vm2[j], vm2[j]};
  }
  return true;
}
