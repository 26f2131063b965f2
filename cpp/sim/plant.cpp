// The MuJoCo plant: convex decomposition of the object's outline, the prism's mass
// properties, the MJCF generated from the hand, the object and the configuration, and the
// stepping and readings. docs/simulation.md describes the scene and why its contact
// settings are what they are.
#include "sim/plant.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <limits>
#include <locale>
#include <map>
#include <sstream>
#include <utility>

#include "core/errors.h"
#include "core/rng.h"
#include "sim/objects.h"

namespace vgrasp {

namespace {

constexpr double kMm = 1e-3;  // metres per millimetre
constexpr double kG = 1e-3;   // kilograms per gram
constexpr double kGravity = 9.81;

// Scene constants that are not configuration (docs/simulation.md explains each).
constexpr double kPalmMass_kg = 0.2;           // the palm and what the lift carries besides the fingers
constexpr double kArmature_kg_m2 = 2e-5;       // reflected rotor inertia of each finger joint's servo
constexpr double kJointStop_rad = 0.05;        // joint stops this far beyond the servo's (ctrl) range
constexpr double kTouchSiteScale = 1.2;        // touch site radius / tip radius: encloses the contact point
constexpr double kTorsionalFriction_m = 0.001; // condim 4 spin friction of the fingertip contacts
constexpr double kLiftMax_mm = 500.0;          // ctrlrange of the lift axis
constexpr double kSettle_s = 0.25;             // the scene settles this long before time 0
constexpr int kMaxFeet = 8;                    // support points per face of the object (see feet())
constexpr double kFootRadius_mm = 0.2;         // the support spheres
constexpr int kBitTable = 1, kBitObject = 2, kBitTip = 4, kBitFoot = 8, kBitLink = 16;  // contype / conaffinity bits

// --- planar helpers ---------------------------------------------------------------------------

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Closed triangle test for a counter-clockwise (positive) triangle a, b, c.
bool in_triangle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& p, double eps) {
  return cross(a, b, p) >= -eps && cross(b, c, p) >= -eps && cross(c, a, p) >= -eps;
}

// The outline cleaned for decomposition: finite, consecutive duplicates and straight
// (collinear) vertices dropped, positive signed area, simple. Throws InputError.
Polygon clean_outline(const Polygon& outline, const char* what) {
  const std::string pre = std::string(what) + ": ";
  for (const Vec2& v : outline)
    if (!v.allFinite()) throw InputError(pre + "the outline has a non-finite coordinate");
  if (outline.empty()) throw InputError(pre + "the outline needs at least 3 distinct points, got 0");
  const Box bb = bounding_box(outline);
  const double scale = std::max({bb.width(), bb.height(), 1e-300});
  const double tol = 1e-9 * scale;
  Polygon p;
  for (const Vec2& v : outline)
    if (p.empty() || (v - p.back()).norm() > tol) p.push_back(v);
  while (p.size() > 1 && (p.front() - p.back()).norm() <= tol) p.pop_back();
  std::vector<Vec2> distinct = p;
  std::sort(distinct.begin(), distinct.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  if (distinct.size() < 3)
    throw InputError(pre + "the outline needs at least 3 distinct points, got " + std::to_string(distinct.size()));
  const auto [e1, e2] = find_self_intersection(p);
  if (e1 >= 0)
    throw InputError(pre + "the outline intersects itself (edges " + std::to_string(e1) + " and " +
                     std::to_string(e2) + ")");
  const double area = signed_area(p);
  if (!(std::abs(area) > 1e-12 * scale * scale)) throw InputError(pre + "the outline encloses no area");
  if (area < 0) std::reverse(p.begin(), p.end());
  // Straight vertices would stall the ear clipping (neither an ear nor reflex).
  bool removed = true;
  while (removed && p.size() > 3) {
    removed = false;
    for (std::size_t i = 0; i < p.size() && p.size() > 3; ++i) {
      const Vec2& a = p[(i + p.size() - 1) % p.size()];
      const Vec2& c = p[(i + 1) % p.size()];
      const Vec2 u = p[i] - a, w = c - p[i];
      if (std::abs(cross(a, p[i], c)) <= 1e-12 * u.norm() * w.norm() && u.dot(w) > 0) {
        p.erase(p.begin() + static_cast<long>(i));
        removed = true;
      }
    }
  }
  return p;
}

// Convex hull, counter-clockwise (positive), by the monotone chain.
Polygon convex_hull(Polygon pts) {
  std::sort(pts.begin(), pts.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (pts.size() < 3) return pts;
  Polygon h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return h;
}

// Where the object stands on the table: the vertices of its footprint's convex hull,
// thinned to at most kMaxFeet by repeatedly dropping the vertex whose removal loses the
// least area. A plane touches a convex body first at hull vertices, so spheres there give
// the table contact a fixed set of points (MuJoCo's plane-mesh contact picks a few vertices
// anew every step, and the switching makes a resting prism rock and creep).
Polygon feet(const Polygon& outline) {
  Polygon h = convex_hull(outline);
  while (h.size() > static_cast<std::size_t>(kMaxFeet)) {
    std::size_t best = 0;
    double loss = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < h.size(); ++i) {
      const double l = cross(h[(i + h.size() - 1) % h.size()], h[i], h[(i + 1) % h.size()]);
      if (l < loss) loss = l, best = i;
    }
    h.erase(h.begin() + static_cast<long>(best));
  }
  return h;
}

}  // namespace

std::vector<Polygon> convex_decomposition(const Polygon& outline) {
  const Polygon p = clean_outline(outline, "convex decomposition");
  const int n = static_cast<int>(p.size());
  const Box bb = bounding_box(p);
  const double eps = 1e-12 * std::max(bb.width(), bb.height()) * std::max(bb.width(), bb.height());

  // Ear clipping on a doubly linked ring of vertex indices. An ear is a convex vertex whose
  // triangle with its two neighbours holds no reflex vertex (only reflex vertices can lie
  // inside it). Each clip leaves the diagonal prev-next behind.
  std::vector<int> prev(static_cast<std::size_t>(n)), next(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    prev[static_cast<std::size_t>(i)] = (i + n - 1) % n;
    next[static_cast<std::size_t>(i)] = (i + 1) % n;
  }
  auto P = [&](int i) -> const Vec2& { return p[static_cast<std::size_t>(i)]; };
  auto pv = [&](int i) { return prev[static_cast<std::size_t>(i)]; };
  auto nx = [&](int i) { return next[static_cast<std::size_t>(i)]; };
  auto is_ear = [&](int i) {
    const int a = pv(i), c = nx(i);
    if (!(cross(P(a), P(i), P(c)) > eps)) return false;
    for (int j = nx(c); j != a; j = nx(j)) {
      if (cross(P(pv(j)), P(j), P(nx(j))) > eps) continue;  // convex: cannot be inside
      if (in_triangle(P(a), P(i), P(c), P(j), eps)) return false;
    }
    return true;
  };
  std::vector<std::vector<int>> pieces;
  std::vector<std::pair<int, int>> diagonals;
  int remaining = n, cur = 0;
  while (remaining > 3) {
    int ear = -1;
    for (int k = 0, i = cur; k < remaining; ++k, i = nx(i))
      if (is_ear(i)) {
        ear = i;
        break;
      }
    if (ear < 0) {
      // Only reachable through rounding on nearly degenerate input: clip the most convex vertex.
      double best = -std::numeric_limits<double>::infinity();
      for (int k = 0, i = cur; k < remaining; ++k, i = nx(i)) {
        const double c = cross(P(pv(i)), P(i), P(nx(i)));
        if (c > best) best = c, ear = i;
      }
    }
    const int a = pv(ear), c = nx(ear);
    pieces.push_back({a, ear, c});
    diagonals.emplace_back(a, c);
    next[static_cast<std::size_t>(a)] = c;
    prev[static_cast<std::size_t>(c)] = a;
    --remaining;
    cur = c;
  }
  pieces.push_back({pv(cur), cur, nx(cur)});

  // Hertel-Mehlhorn: remove each diagonal whose removal leaves the merged piece convex at
  // both of its ends (the other angles are unchanged).
  std::map<std::pair<int, int>, int> owner;  // directed edge -> piece
  for (std::size_t k = 0; k < pieces.size(); ++k)
    for (std::size_t j = 0; j < pieces[k].size(); ++j)
      owner[{pieces[k][j], pieces[k][(j + 1) % pieces[k].size()]}] = static_cast<int>(k);
  auto position = [](const std::vector<int>& v, int x) {
    return static_cast<std::size_t>(std::find(v.begin(), v.end(), x) - v.begin());
  };
  for (const auto& [d0, d1] : diagonals) {
    // Orient the diagonal so that piece A runs a -> b and piece B runs b -> a.
    int a = d0, b = d1;
    auto ia = owner.find({a, b});
    if (ia == owner.end()) std::swap(a, b), ia = owner.find({a, b});
    const auto ib = owner.find({b, a});
    if (ia == owner.end() || ib == owner.end()) continue;
    const int A = ia->second, B = ib->second;
    std::vector<int>& va = pieces[static_cast<std::size_t>(A)];
    std::vector<int>& vb = pieces[static_cast<std::size_t>(B)];
    const std::size_t na = va.size(), nb = vb.size();
    const std::size_t a_in_a = position(va, a), b_in_a = position(va, b);
    const std::size_t a_in_b = position(vb, a), b_in_b = position(vb, b);
    const int a_prev = va[(a_in_a + na - 1) % na], a_next = vb[(a_in_b + 1) % nb];
    const int b_prev = vb[(b_in_b + nb - 1) % nb], b_next = va[(b_in_a + 1) % na];
    if (cross(P(a_prev), P(a), P(a_next)) < -eps || cross(P(b_prev), P(b), P(b_next)) < -eps) continue;
    // Merged ring: A from b round to a, then B from after a to before b.
    std::vector<int> merged;
    merged.reserve(na + nb - 2);
    for (std::size_t j = 0; j < na; ++j) merged.push_back(va[(b_in_a + j) % na]);
    for (std::size_t j = 2; j < nb; ++j) merged.push_back(vb[(b_in_b + j) % nb]);
    owner.erase({a, b});
    owner.erase({b, a});
    for (std::size_t j = 0; j < merged.size(); ++j) owner[{merged[j], merged[(j + 1) % merged.size()]}] = A;
    va = std::move(merged);
    vb.clear();
  }

  std::vector<Polygon> out;
  for (const auto& v : pieces) {
    if (v.empty()) continue;
    Polygon q;
    q.reserve(v.size());
    for (int i : v) q.push_back(P(i));
    out.push_back(std::move(q));
  }
  return out;
}

PrismMassProperties prism_mass_properties(const Polygon& outline_mm, double height_mm, double mass_g) {
  if (!(height_mm > 0) || !std::isfinite(height_mm))
    throw InputError("prism mass properties: the height must be positive, got " + std::to_string(height_mm));
  if (!(mass_g > 0) || !std::isfinite(mass_g))
    throw InputError("prism mass properties: the mass must be positive, got " + std::to_string(mass_g));
  const Polygon p = clean_outline(outline_mm, "prism mass properties");
  const Vec2 c = area_centroid(p);
  // Area and second moments about the centroid (Green's theorem over the edges).
  double a2 = 0, sxx = 0, syy = 0, sxy = 0;  // 2 A, 12 int x^2, 12 int y^2, 24 int xy
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 u = p[i] - c, w = p[(i + 1) % p.size()] - c;
    const double cr = u.x() * w.y() - w.x() * u.y();
    a2 += cr;
    sxx += cr * (u.x() * u.x() + u.x() * w.x() + w.x() * w.x());
    syy += cr * (u.y() * u.y() + u.y() * w.y() + w.y() * w.y());
    sxy += cr * (u.x() * w.y() + 2 * u.x() * u.y() + 2 * w.x() * w.y() + w.x() * u.y());
  }
  const double area = 0.5 * a2 * kMm * kMm;  // m^2
  const double ixx_a = sxx / 12.0 * std::pow(kMm, 4), iyy_a = syy / 12.0 * std::pow(kMm, 4);
  const double ixy_a = sxy / 24.0 * std::pow(kMm, 4);
  const double m = mass_g * kG, h = height_mm * kMm;
  const double per_area = m / area;  // kg per m^2 of footprint
  PrismMassProperties out;
  out.mass_kg = m;
  out.centre_of_mass_mm = Eigen::Vector3d(c.x(), c.y(), 0.5 * height_mm);
  Eigen::Matrix3d& I = out.inertia_kg_m2;
  I(0, 0) = per_area * iyy_a + m * h * h / 12.0;  // int (y^2 + z^2) dm
  I(1, 1) = per_area * ixx_a + m * h * h / 12.0;  // int (x^2 + z^2) dm
  I(2, 2) = per_area * (ixx_a + iyy_a);
  I(0, 1) = I(1, 0) = -per_area * ixy_a;
  I(0, 2) = I(2, 0) = I(1, 2) = I(2, 1) = 0.0;  // symmetric about the mid-height plane
  return out;
}

SceneObject scene_object(const ObjectSpec& spec, const SimulationConfig& cfg, const Vec2& position_mm,
                         double yaw_rad) {
  SceneObject o;
  o.outline_mm = spec.outline_mm;
  o.height_mm = cfg.object_height_mm.value_or(spec.height_mm);
  o.mass_g = cfg.object_mass_g.value_or(spec.mass_g);
  o.friction = cfg.object_friction.value_or(spec.friction);
  o.position_mm = position_mm;
  o.yaw_rad = yaw_rad;
  return o;
}

// --- the MJCF ---------------------------------------------------------------------------------

namespace {

// Writes numbers in full precision and the C locale, so the same inputs give the same text.
class Xml {
 public:
  Xml() {
    s_.imbue(std::locale::classic());
    s_ << std::setprecision(17);
  }
  template <typename T>
  Xml& operator<<(const T& v) {
    s_ << v;
    return *this;
  }
  /// Space-separated numbers.
  Xml& nums(std::initializer_list<double> v) {
    bool first = true;
    for (double x : v) {
      if (!first) s_ << ' ';
      s_ << x;
      first = false;
    }
    return *this;
  }
  std::string str() const { return s_.str(); }

 private:
  std::ostringstream s_;
};

// The scene's MJCF (SI units). `pieces` are the object's convex pieces and `mp` its mass
// properties, both in the object's frame (the outline's centroid at the origin).
std::string build_mjcf(const HandGeometry& hand, const SceneObject& obj, const Polygon& outline_local,
                       const std::vector<Polygon>& pieces, const PrismMassProperties& mp,
                       const SimulationConfig& cfg, const PlantRealism& real) {
  const double tip_r = hand.tip_radius_mm * kMm;
  // The links' thickness (capsule radius): their inertia, and under realism their collisions.
  const double link_r = std::min(5.0, 0.75 * hand.tip_radius_mm) * kMm;
  const bool collide = real.link_collisions;
  // Collision bits: ideal, tips meet only the object; with link collisions, tips, links and
  // the palm also meet the table, each other (other fingers; MuJoCo skips parent-child) and
  // the object.
  const int tip_aff = collide ? (kBitTable | kBitTip | kBitLink) : 0;
  const int link_type = collide ? kBitLink : 0;
  const int link_aff = collide ? (kBitTable | kBitObject | kBitTip | kBitLink) : 0;
  const double table_mu = real.table_friction > 0 ? real.table_friction : cfg.table_friction;
  const double link_m = cfg.link_mass_g * kG;
  const double hand_mass = kPalmMass_kg + 4 * 3 * link_m;
  const double arm_damping = 2.0 * std::sqrt(cfg.arm_kp * hand_mass);  // critical, hand alone
  const double tc = cfg.contact_timeconst_s;
  Xml x;
  x << "<mujoco model=\"vgrasp\">\n"
    << "  <compiler angle=\"radian\" autolimits=\"true\" inertiafromgeom=\"auto\"/>\n"
    << "  <option timestep=\"" << cfg.timestep_s << "\" gravity=\"0 0 " << -kGravity
    << "\" cone=\"elliptic\" noslip_iterations=\"" << cfg.noslip_iterations << "\" integrator=\"Euler\"/>\n"
    << "  <size nconmax=\"150\" njmax=\"400\"/>\n";

  // The object's convex pieces as prisms, in the object's frame (metres).
  x << "  <asset>\n";
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    x << "    <mesh name=\"object_piece" << k << "\" vertex=\"";
    bool first = true;
    for (double z : {0.0, obj.height_mm * kMm})
      for (const Vec2& v : pieces[k]) {
        if (!first) x << "  ";
        x.nums({v.x() * kMm, v.y() * kMm, z});
        first = false;
      }
    x << "\"/>\n";
  }
  x << "  </asset>\n";

  // Contact parameters. Priority decides which geom's friction, condim, solref and solimp
  // a pair uses: the table (1) over the object (0) for object-table contacts, the tips (2)
  // over the object for grasp contacts. The tips carry the object's friction coefficient.
  Xml contact;
  contact << "solref=\"" << tc << " 1\" solimp=\"0.9 0.95 0.001\"";
  const std::string solver = contact.str();

  x << "  <worldbody>\n"
    << "    <geom name=\"table\" type=\"plane\" size=\"0.5 0.5 0.01\" priority=\"1\" condim=\"3\" friction=\""
    << table_mu << " 0.005 0.0001\" contype=\"" << kBitTable << "\" conaffinity=\"0\" " << solver
    << "/>\n";

  // The hand: the palm on the arm's vertical slide; finger bases in the palm's plane.
  const double palm_z = (hand.base_height_mm + hand.tip_plane_height_mm) * kMm;
  x << "    <body name=\"palm\" pos=\"0 0 " << palm_z << "\">\n"
    << "      <joint name=\"lift\" type=\"slide\" axis=\"0 0 1\" damping=\"" << arm_damping << "\"/>\n"
    << "      <geom name=\"palm\" type=\"box\" size=\"0.03 0.03 0.005\" pos=\"0 0 0.01\" mass=\"" << kPalmMass_kg
    << "\" contype=\"0\" conaffinity=\"" << (collide ? kBitObject | kBitTable : 0) << "\"/>\n";
  for (int f = 0; f < 4; ++f) {
    const FingerGeometry& g = hand.fingers[static_cast<std::size_t>(f)];
    auto joint = [&](int k, const char* axis) {
      const std::size_t kk = static_cast<std::size_t>(k);
      x << "<joint name=\"f" << f << "_q" << k << "\" type=\"hinge\" axis=\"" << axis << "\" range=\""
        << g.q_min[kk] - kJointStop_rad << ' ' << g.q_max[kk] + kJointStop_rad << "\" damping=\""
        << cfg.joint_damping << "\" armature=\"" << kArmature_kg_m2 << "\"/>";
    };
    auto link = [&](int k) {
      x << "<geom name=\"f" << f << "_link" << k << "\" type=\"capsule\" fromto=\"0 0 0 "
        << g.link_mm[static_cast<std::size_t>(k - 1)] * kMm << " 0 0\" size=\"" << link_r << "\" mass=\"" << link_m
        << "\" contype=\"" << link_type << "\" conaffinity=\"" << link_aff << "\" " << solver << "/>";
    };
    // Link 1's body turns the frame to the finger's heading (x along it, z up), so the
    // flexion axes are the local y axis: a positive angle turns x toward -z (down).
    x << "      <body name=\"f" << f << "_link1\" pos=\"" << g.base_mm.x() * kMm << ' ' << g.base_mm.y() * kMm
      << " 0\" quat=\"" << std::cos(0.5 * g.heading_rad) << " 0 0 " << std::sin(0.5 * g.heading_rad) << "\">\n"
      << "        ";
    joint(0, "0 0 1");
    x << "\n        ";
    joint(1, "0 1 0");
    x << "\n        ";
    link(1);
    x << "\n        <body name=\"f" << f << "_link2\" pos=\"" << g.link_mm[0] * kMm << " 0 0\">\n          ";
    joint(2, "0 1 0");
    x << "\n          ";
    link(2);
    x << "\n          <body name=\"f" << f << "_link3\" pos=\"" << g.link_mm[1] * kMm << " 0 0\">\n            ";
    joint(3, "0 1 0");
    x << "\n            ";
    link(3);
    const double l3 = g.link_mm[2] * kMm;
    x << "\n            <geom name=\"f" << f << "_tip\" type=\"sphere\" pos=\"" << l3 << " 0 0\" size=\"" << tip_r
      << "\" mass=\"0\" priority=\"2\" condim=\"4\" friction=\"" << obj.friction << ' ' << kTorsionalFriction_m
      << " 0\" contype=\"" << kBitTip << "\" conaffinity=\"" << tip_aff << "\" " << solver << "/>\n"
      << "            <site name=\"f" << f << "_touch\" type=\"sphere\" pos=\"" << l3 << " 0 0\" size=\""
      << kTouchSiteScale * tip_r << "\"/>\n"
      << "          </body>\n        </body>\n      </body>\n";
  }
  x << "    </body>\n";

  // The object: a free body, frame at the outline's centroid on the bottom face.
  const double cy = std::cos(0.5 * obj.yaw_rad), sy = std::sin(0.5 * obj.yaw_rad);
  x << "    <body name=\"object\" pos=\"" << obj.position_mm.x() * kMm << ' ' << obj.position_mm.y() * kMm
    << " 0\" quat=\"" << cy << " 0 0 " << sy << "\">\n"
    << "      <freejoint name=\"object\"/>\n";
  const Eigen::Matrix3d& I = mp.inertia_kg_m2;
  x << "      <inertial pos=\"" << real.com_offset_mm.x() * kMm << ' ' << real.com_offset_mm.y() * kMm << ' '
    << 0.5 * obj.height_mm * kMm << "\" mass=\"" << mp.mass_kg << "\" fullinertia=\"";
  x.nums({I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)});
  x << "\"/>\n";
  // The pieces meet the fingertips; small spheres at the support points of the bottom and
  // top faces meet the table (feet()), so the object also rests on the table on its top
  // or, through the corners of both faces, on a side.
  for (std::size_t k = 0; k < pieces.size(); ++k)
    x << "      <geom name=\"object_piece" << k << "\" type=\"mesh\" mesh=\"object_piece" << k
      << "\" priority=\"0\" condim=\"4\" friction=\"" << obj.friction << ' ' << kTorsionalFriction_m
      << " 0\" contype=\"" << kBitObject << "\" conaffinity=\"" << kBitTip << "\" " << solver << "/>\n";
  const double rf = kFootRadius_mm * kMm;
  const Polygon support = feet(outline_local);
  for (std::size_t k = 0; k < support.size(); ++k) {
    // Each sphere just inside its corner, touching the face's plane.
    const Vec2 c = support[k] - kFootRadius_mm * (support[k]).normalized();
    for (int top = 0; top < 2; ++top)
      x << "      <geom name=\"object_foot" << k << (top ? "t" : "b") << "\" type=\"sphere\" size=\"" << rf
        << "\" pos=\"" << c.x() * kMm << ' ' << c.y() * kMm << ' ' << (top ? obj.height_mm * kMm - rf : rf)
        << "\" mass=\"0\" condim=\"3\" contype=\"" << kBitFoot << "\" conaffinity=\"" << kBitTable << "\" "
        << solver << "/>\n";
  }
  x << "    </body>\n  </worldbody>\n";

  // Servos: the arm carries the hand's weight as a feed-forward term (biasprm[0]), so the
  // lift reading is the set-point when nothing is held; joints are plain position servos.
  x << "  <actuator>\n"
    << "    <general name=\"lift\" joint=\"lift\" ctrlrange=\"0 " << kLiftMax_mm * kMm
    << "\" gaintype=\"fixed\" gainprm=\"" << cfg.arm_kp << "\" biastype=\"affine\" biasprm=\""
    << hand_mass * kGravity << ' ' << -cfg.arm_kp << " 0\"/>\n";
  for (int f = 0; f < 4; ++f) {
    const FingerGeometry& g = hand.fingers[static_cast<std::size_t>(f)];
    for (int k = 0; k < 4; ++k)
      x << "    <position name=\"f" << f << "_q" << k << "\" joint=\"f" << f << "_q" << k << "\" kp=\""
        << (real.servo_kp[static_cast<std::size_t>(f)] > 0 ? real.servo_kp[static_cast<std::size_t>(f)] : cfg.servo_kp)
        << "\" ctrlrange=\"" << g.q_min[static_cast<std::size_t>(k)] << ' '
        << g.q_max[static_cast<std::size_t>(k)] << "\"/>\n";
  }
  x << "  </actuator>\n  <sensor>\n";
  for (int f = 0; f < 4; ++f) x << "    <touch name=\"f" << f << "_touch\" site=\"f" << f << "_touch\"/>\n";
  x << "  </sensor>\n</mujoco>\n";
  return x.str();
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
struct VfsDeleter {
  void operator()(mjVFS* v) const {
    mj_deleteVFS(v);
    delete v;
  }
};

// Loads MJCF text through a one-file virtual file system. Throws Error with MuJoCo's message.
mjModel* load_from_string(const std::string& xml) {
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);  // ~4 MB: never on the stack
  mj_defaultVFS(vfs.get());
  const char* name = "vgrasp_scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw Error("plant: could not hold the generated model in MuJoCo's virtual file system");
  const int id = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[id], xml.data(), xml.size());
  char err[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), err, sizeof err);
  if (!m) {
    std::string msg = err;
    std::replace(msg.begin(), msg.end(), '\n', ' ');
    throw Error("plant: MuJoCo refused the generated model: " + msg);
  }
  return m;
}

int must_id(const mjModel* m, int type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw Error("plant: the generated model lacks '" + name + "'");
  return id;
}

}  // namespace

// --- the plant --------------------------------------------------------------------------------

struct Plant::Impl {
  std::unique_ptr<mjModel, ModelDeleter> m;
  std::unique_ptr<mjData, DataDeleter> d;
  std::array<std::array<int, 4>, 4> qadr{}, act{};  // per finger and joint: qpos address, actuator
  std::array<JointVec, 4> q_min{}, q_max{};
  int lift_qadr = 0, lift_act = 0;
  std::array<int, 4> tip_site{}, tip_geom{}, touch_adr{};
  int object_body = 0, object_geom0 = 0, object_ngeom = 0, table_geom = 0;
  Polygon outline_local_mm;  // the outline about its centroid (object frame)
  double height_mm = 0;
  double noise_n = 0;
  Rng rng;
  std::array<double, 4> touch{};
  // Realism (sim/realism.h); `exact` skips all of it, so the ideal plant is today's, bit for bit.
  PlantRealism real;
  bool exact = true;
  Rng real_rng;
  double lag_alpha = 1.0;                       // per step, 1 - exp(-dt / servo_lag_s)
  std::array<JointVec, 4> cmd{}, played{}, lagged{}, q_read{};  // true-angle set-points and readings
  std::array<double, 4> hyst{};                 // the tactile play's output

  void read_touch() noexcept {
    if (!real.tactile_model) {
      for (std::size_t f = 0; f < 4; ++f) {
        const double t = d->sensordata[touch_adr[f]] + (noise_n > 0 ? noise_n * rng.normal() : 0.0);
        touch[f] = t > 0 ? t : 0.0;
      }
      return;
    }
    // The sensor: what the contacts on its fingertip push along its own normal, which is
    // the true contact normal tilted by the sensor's frame error.
    std::array<double, 4> raw{};
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& c = d->contact[i];
      if (c.efc_address < 0) continue;
      for (std::size_t f = 0; f < 4; ++f) {
        if (c.geom1 != tip_geom[f] && c.geom2 != tip_geom[f]) continue;
        mjtNum w[6];
        mj_contactForce(m.get(), d.get(), i, w);
        const double tilt = real.tactile_tilt_rad[f], az = real.tactile_azimuth_rad[f];
        raw[f] += w[0] * std::cos(tilt) + (w[1] * std::cos(az) + w[2] * std::sin(az)) * std::sin(tilt);
      }
    }
    const double sigma = std::sqrt(noise_n * noise_n + real.tactile_noise_n * real.tactile_noise_n);
    for (std::size_t f = 0; f < 4; ++f) {
      double x = raw[f] < real.tactile_dead_zone_n ? 0.0 : raw[f];  // the transducer's dead zone
      x *= real.tactile_gain[f];
      const double h = 0.5 * real.tactile_hysteresis_n;  // play: the output lags reversals by h
      hyst[f] = std::clamp(hyst[f], x - h, x + h);
      x = hyst[f];
      if (real.tactile_saturation_n > 0) x = std::min(x, real.tactile_saturation_n);
      x += real.tactile_drift_n_per_s[f] * d->time;
      if (sigma > 0) x += sigma * real_rng.normal();
      touch[f] = x > 0 ? x : 0.0;
    }
  }
  void read_joints() noexcept {
    for (std::size_t f = 0; f < 4; ++f)
      for (std::size_t k = 0; k < 4; ++k) {
        double q = d->qpos[qadr[f][k]] + real.zero_offset_rad[f][k];
        if (real.joint_noise_rad > 0) q += real.joint_noise_rad * real_rng.normal();
        if (real.joint_quantum_rad > 0) q = real.joint_quantum_rad * std::round(q / real.joint_quantum_rad);
        q_read[f][k] = q;
      }
  }
  // The servo set-points: the commanded true angle through the drive's play, then the
  // servo's first-order lag.
  void drive() noexcept {
    const double b = 0.5 * real.backlash_rad;
    for (std::size_t f = 0; f < 4; ++f)
      for (std::size_t k = 0; k < 4; ++k) {
        played[f][k] = std::clamp(played[f][k], cmd[f][k] - b, cmd[f][k] + b);
        lagged[f][k] += lag_alpha * (played[f][k] - lagged[f][k]);
        d->ctrl[act[f][k]] = lagged[f][k];
      }
  }
  std::vector<Eigen::Vector3d> face(double z_mm) const {
    const ObjectPose pose = pose_now();
    std::vector<Eigen::Vector3d> out;
    out.reserve(outline_local_mm.size());
    for (const Vec2& v : outline_local_mm)
      out.push_back(pose.position_mm + pose.rotation * Eigen::Vector3d(v.x(), v.y(), z_mm));
    return out;
  }
  /// Calls f(finger, contact index) for every active contact between a fingertip and the
  /// object (the truth the judge and the tests read; the controller never does).
  template <class F>
  void for_each_tip_object_contact(F&& f) const {
    auto is_object = [&](int g) { return g >= object_geom0 && g < object_geom0 + object_ngeom; };
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& c = d->contact[i];
      if (c.efc_address < 0) continue;
      for (std::size_t k = 0; k < 4; ++k) {
        const int tip = tip_geom[k];
        if ((c.geom1 == tip && is_object(c.geom2)) || (c.geom2 == tip && is_object(c.geom1))) f(k, i);
      }
    }
  }
  ObjectPose pose_now() const noexcept {
    ObjectPose p;
    const mjtNum* x = d->xpos + 3 * object_body;
    const mjtNum* r = d->xmat + 9 * object_body;
    p.position_mm = Eigen::Vector3d(x[0], x[1], x[2]) / kMm;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) p.rotation(i, j) = r[3 * i + j];
    return p;
  }
};

Plant::Plant(const HandGeometry& hand, const SceneObject& object, const SimulationConfig& cfg, std::uint64_t noise_seed,
             const PlantRealism& realism)
    : impl_(std::make_unique<Impl>()), hand_(hand), object_(object) {
  // MuJoCo prints its warnings (e.g. an unstable simulation) on stderr; vgrasp reports
  // them itself (Plant::unstable), so they are silenced. Set once, before any stepping.
  static const bool quiet = [] {
    mju_user_warning = [](const char*) {};
    return true;
  }();
  (void)quiet;
  if (!(cfg.timestep_s > 0) || !std::isfinite(cfg.timestep_s))
    throw ConfigError("simulation.timestep_s: expected a positive step, got " + std::to_string(cfg.timestep_s));
  if (!object.position_mm.allFinite() || !std::isfinite(object.yaw_rad))
    throw InputError("plant: the object's position and yaw must be finite");
  if (!(object.friction > 0) || !std::isfinite(object.friction))
    throw InputError("plant: the object's friction must be positive, got " + std::to_string(object.friction));
  const PrismMassProperties mp = prism_mass_properties(object.outline_mm, object.height_mm, object.mass_g);
  const Vec2 centroid(mp.centre_of_mass_mm.x(), mp.centre_of_mass_mm.y());
  Impl& s = *impl_;
  for (const Vec2& v : object.outline_mm) s.outline_local_mm.push_back(v - centroid);
  s.height_mm = object.height_mm;
  std::vector<Polygon> pieces = convex_decomposition(s.outline_local_mm);
  PrismMassProperties mp_local = mp;
  mp_local.centre_of_mass_mm.head<2>().setZero();

  // Start postures before building anything: an unreachable start is the caller's error.
  // The plant's true geometry is posed by the solver alone: it need not make a valid
  // planning range (the controller plans with its own model's ranges, hand/kinematics.h).
  std::array<JointVec, 4> q_start{};
  for (std::size_t f = 0; f < 4; ++f) {
    const FingerGeometry& g = hand.fingers[f];
    if (!solve_finger_posture(g, hand.base_height_mm, g.start_mm, q_start[f]))
      throw Error("plant: the " + g.name + "'s start point (" + std::to_string(g.start_mm.x()) + ", " +
                  std::to_string(g.start_mm.y()) + ") mm is out of its reach");
    s.q_min[f] = g.q_min;
    s.q_max[f] = g.q_max;
  }

  s.real = realism;
  s.exact = realism.ideal();
  mjcf_ = build_mjcf(hand, object, s.outline_local_mm, pieces, mp_local, cfg, realism);
  s.m.reset(load_from_string(mjcf_));
  s.d.reset(mj_makeData(s.m.get()));
  if (!s.d) throw Error("plant: MuJoCo could not allocate the simulation data");
  const mjModel* m = s.m.get();
  mjData* d = s.d.get();

  for (int f = 0; f < 4; ++f) {
    const std::string p = "f" + std::to_string(f) + "_";
    for (int k = 0; k < 4; ++k) {
      const std::string jn = p + "q" + std::to_string(k);
      s.qadr[static_cast<std::size_t>(f)][static_cast<std::size_t>(k)] = m->jnt_qposadr[must_id(m, mjOBJ_JOINT, jn)];
      s.act[static_cast<std::size_t>(f)][static_cast<std::size_t>(k)] = must_id(m, mjOBJ_ACTUATOR, jn);
    }
    s.tip_site[static_cast<std::size_t>(f)] = must_id(m, mjOBJ_SITE, p + "touch");
    s.tip_geom[static_cast<std::size_t>(f)] = must_id(m, mjOBJ_GEOM, p + "tip");
    s.touch_adr[static_cast<std::size_t>(f)] = m->sensor_adr[must_id(m, mjOBJ_SENSOR, p + "touch")];
  }
  s.lift_qadr = m->jnt_qposadr[must_id(m, mjOBJ_JOINT, "lift")];
  s.lift_act = must_id(m, mjOBJ_ACTUATOR, "lift");
  s.object_body = must_id(m, mjOBJ_BODY, "object");
  s.object_geom0 = must_id(m, mjOBJ_GEOM, "object_piece0");
  s.table_geom = must_id(m, mjOBJ_GEOM, "table");
  s.object_ngeom = static_cast<int>(pieces.size());

  // Start posture, servos holding it, then a short settle (object onto the table, fingers
  // sagging their last fraction of a degree); the trial's clock starts after it.
  for (std::size_t f = 0; f < 4; ++f)
    for (std::size_t k = 0; k < 4; ++k) {
      d->qpos[s.qadr[f][k]] = q_start[f][k];
      d->ctrl[s.act[f][k]] = q_start[f][k];
    }
  d->ctrl[s.lift_act] = 0.0;
  mj_forward(m, d);
  const int settle_steps = static_cast<int>(std::ceil(kSettle_s / m->opt.timestep));
  for (int i = 0; i < settle_steps; ++i) mj_step(m, d);
  mj_kinematics(m, d);
  d->time = 0.0;
  s.noise_n = cfg.touch_noise_n;
  s.rng.reseed(noise_seed);
  s.real_rng.reseed(noise_seed * 0x94D049BB133111EBULL + 0x7EA1ULL);
  s.lag_alpha = realism.servo_lag_s > 0 ? 1.0 - std::exp(-m->opt.timestep / realism.servo_lag_s) : 1.0;
  for (std::size_t f = 0; f < 4; ++f)
    for (std::size_t k = 0; k < 4; ++k) s.cmd[f][k] = s.played[f][k] = s.lagged[f][k] = q_start[f][k];
  s.read_joints();
  s.read_touch();
}

Plant::~Plant() = default;

void Plant::step() noexcept {
  Impl& s = *impl_;
  if (!s.exact) s.drive();
  mj_step(s.m.get(), s.d.get());
  // mj_step leaves positions one step ahead of the kinematics it computed; bring the
  // world positions (truth) up to date with the joint readings.
  mj_kinematics(s.m.get(), s.d.get());
  if (!s.exact) s.read_joints();
  s.read_touch();
}

double Plant::time_s() const noexcept { return impl_->d->time; }

bool Plant::unstable() const noexcept {
  const mjData* d = impl_->d.get();
  return d->warning[mjWARN_BADQACC].number > 0 || d->warning[mjWARN_BADQPOS].number > 0 ||
         d->warning[mjWARN_BADQVEL].number > 0;
}
double Plant::timestep_s() const noexcept { return impl_->m->opt.timestep; }

void Plant::set_joint_targets(int finger, const JointVec& q) noexcept {
  if (finger < 0 || finger > 3) return;
  Impl& s = *impl_;
  const std::size_t f = static_cast<std::size_t>(finger);
  for (std::size_t k = 0; k < 4; ++k) {
    if (!std::isfinite(q[k])) continue;  // a non-finite set-point is ignored, the old one kept
    if (s.exact) {
      s.d->ctrl[s.act[f][k]] = std::clamp(q[k], s.q_min[f][k], s.q_max[f][k]);
    } else {
      // The controller's angle is its reading's: the true set-point is off by the zero error.
      s.cmd[f][k] = std::clamp(q[k] - s.real.zero_offset_rad[f][k], s.q_min[f][k], s.q_max[f][k]);
    }
  }
}

void Plant::set_lift_mm(double mm) noexcept {
  if (!std::isfinite(mm)) return;
  impl_->d->ctrl[impl_->lift_act] = std::clamp(mm, 0.0, kLiftMax_mm) * kMm;
}

JointVec Plant::joint_positions(int finger) const noexcept {
  JointVec q;
  q.fill(std::numeric_limits<double>::quiet_NaN());
  if (finger < 0 || finger > 3) return q;
  const Impl& s = *impl_;
  if (!s.exact) return s.q_read[static_cast<std::size_t>(finger)];
  for (std::size_t k = 0; k < 4; ++k) q[k] = s.d->qpos[s.qadr[static_cast<std::size_t>(finger)][k]];
  return q;
}

JointVec Plant::true_joint_positions(int finger) const noexcept {
  JointVec q;
  q.fill(std::numeric_limits<double>::quiet_NaN());
  if (finger < 0 || finger > 3) return q;
  const Impl& s = *impl_;
  for (std::size_t k = 0; k < 4; ++k) q[k] = s.d->qpos[s.qadr[static_cast<std::size_t>(finger)][k]];
  return q;
}

const PlantRealism& Plant::realism() const noexcept { return impl_->real; }

double Plant::object_lowest_mm() const noexcept {
  const Impl& s = *impl_;
  const ObjectPose pose = s.pose_now();
  double lo = std::numeric_limits<double>::infinity();
  for (const Vec2& v : s.outline_local_mm)
    for (double z : {0.0, s.height_mm}) lo = std::min(lo, (pose.position_mm + pose.rotation * Eigen::Vector3d(v.x(), v.y(), z)).z());
  return lo;
}

double Plant::object_tilt_deg() const noexcept {
  const double c = std::clamp(impl_->pose_now().rotation(2, 2), -1.0, 1.0);
  return std::acos(c) * 180.0 / 3.14159265358979323846;
}

std::array<bool, 4> Plant::tips_touching_object() const noexcept {
  std::array<bool, 4> out{};
  impl_->for_each_tip_object_contact([&](std::size_t f, int) { out[f] = true; });
  return out;
}

Eigen::Vector3d Plant::tip_object_contact_mm(int finger) const noexcept {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  if (finger >= 0 && finger <= 3) {
    const Impl& s = *impl_;
    s.for_each_tip_object_contact([&](std::size_t f, int i) {
      if (f != static_cast<std::size_t>(finger)) return;
      const mjContact& c = s.d->contact[i];
      sum += Eigen::Vector3d(c.pos[0], c.pos[1], c.pos[2]) / kMm;
      ++n;
    });
  }
  if (n == 0) return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  return sum / n;
}

void Plant::apply_tip_force(int finger, const Eigen::Vector3d& force_n) noexcept {
  if (finger < 0 || finger > 3 || !force_n.allFinite()) return;
  Impl& s = *impl_;
  const int site = s.tip_site[static_cast<std::size_t>(finger)];
  mjtNum f[3] = {force_n.x(), force_n.y(), force_n.z()}, t[3] = {0, 0, 0};
  mjtNum point[3] = {s.d->site_xpos[3 * site], s.d->site_xpos[3 * site + 1], s.d->site_xpos[3 * site + 2]};
  mju_zero(s.d->qfrc_applied, s.m->nv);
  mj_applyFT(s.m.get(), s.d.get(), f, t, point, s.m->site_bodyid[site], s.d->qfrc_applied);
}

bool Plant::object_on_table() const noexcept {
  const Impl& s = *impl_;
  for (int i = 0; i < s.d->ncon; ++i) {
    const mjContact& c = s.d->contact[i];
    if (c.efc_address < 0) continue;
    if (c.geom1 == s.table_geom || c.geom2 == s.table_geom) {
      const int other = c.geom1 == s.table_geom ? c.geom2 : c.geom1;
      if (s.m->geom_bodyid[other] == s.object_body) return true;
    }
  }
  return false;
}

double Plant::lift_mm() const noexcept { return impl_->d->qpos[impl_->lift_qadr] / kMm; }

std::array<double, 4> Plant::touch() const noexcept { return impl_->touch; }

Eigen::Vector3d Plant::fingertip_world_mm(int finger) const noexcept {
  if (finger < 0 || finger > 3) return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  const mjtNum* p = impl_->d->site_xpos + 3 * impl_->tip_site[static_cast<std::size_t>(finger)];
  return Eigen::Vector3d(p[0], p[1], p[2]) / kMm;
}

ObjectPose Plant::object_pose() const noexcept { return impl_->pose_now(); }

std::vector<Eigen::Vector3d> Plant::object_bottom_world() const { return impl_->face(0.0); }
std::vector<Eigen::Vector3d> Plant::object_top_world() const { return impl_->face(impl_->height_mm); }

std::array<double, 4> Plant::contact_normal_force() const noexcept {
  const Impl& s = *impl_;
  std::array<double, 4> out{};
  s.for_each_tip_object_contact([&](std::size_t f, int i) {
    mjtNum w[6];
    mj_contactForce(s.m.get(), s.d.get(), i, w);
    out[f] += w[0];
  });
  return out;
}

// --- truth for the camera: the finger links (kept at the end, a separate accessor) ---

FingerChain Plant::finger_chain_world_mm(int finger) const noexcept {
  FingerChain out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (auto& p : out.points) p = Eigen::Vector3d::Constant(nan);
  if (finger < 0 || finger > 3) return out;
  const mjModel* m = impl_->m.get();
  const mjData* d = impl_->d.get();
  out.points[3] = fingertip_world_mm(finger);
  // From the tip inwards: each link's proximal end is its end farther from the next point.
  for (int k = 3; k >= 1; --k) {
    const std::string name = "f" + std::to_string(finger) + "_link" + std::to_string(k);
    const int g = mj_name2id(m, mjOBJ_GEOM, name.c_str());
    if (g < 0 || m->geom_type[g] != mjGEOM_CAPSULE) return out;
    const mjtNum* c = d->geom_xpos + 3 * g;
    const mjtNum* r = d->geom_xmat + 9 * g;
    const Eigen::Vector3d centre(c[0], c[1], c[2]), axis(r[2], r[5], r[8]);
    const double half = m->geom_size[3 * g + 1];
    const Eigen::Vector3d e1 = (centre + half * axis) / kMm, e2 = (centre - half * axis) / kMm;
    const Eigen::Vector3d& next = out.points[static_cast<std::size_t>(k)];
    out.points[static_cast<std::size_t>(k - 1)] = (e1 - next).norm() > (e2 - next).norm() ? e1 : e2;
    if (k == 3) out.radius_mm = m->geom_size[3 * g] / kMm;
  }
  return out;
}

}  // namespace vgrasp
