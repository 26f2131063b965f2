// The scene's MJCF (sim/mjcf.h): header and assets, the table, the hand, the object, the
// servos and sensors, each written by its own function in that order.
#include "sim/mjcf.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <iomanip>
#include <limits>
#include <locale>
#include <sstream>

namespace vgrasp {

namespace {

using mjcf::kG;
using mjcf::kLiftMax_mm;
using mjcf::kMm;
constexpr double kGravity = 9.81;

// Scene constants that are not configuration (docs/simulation.md explains each).
constexpr double kPalmMass_kg = 0.2;            // the palm and what the lift carries besides the fingers
constexpr double kArmature_kg_m2 = 2e-5;        // reflected rotor inertia of each finger joint's servo
constexpr double kJointStop_rad = 0.05;         // joint stops this far beyond the servo's (ctrl) range
constexpr double kTouchSiteScale = 1.2;         // touch site radius / tip radius: encloses the contact point
constexpr double kTorsionalFriction_m = 0.001;  // condim 4 spin friction of the fingertip contacts
constexpr int kMaxFeet = 8;                     // support points per face of the object (see feet())
constexpr double kFootRadius_mm = 0.2;          // the support spheres
constexpr int kBitTable = 1, kBitObject = 2, kBitTip = 4, kBitFoot = 8, kBitLink = 16;  // contype / conaffinity bits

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

// What the parts of the scene share: the inputs and what follows from them.
struct Scene {
  const HandGeometry& hand;
  const SceneObject& obj;
  const SimulationConfig& cfg;
  const PlantRealism& real;
  double link_m;       // kg, each finger link
  double hand_mass;    // kg, what the lift carries: the palm and the links
  std::string solver;  // the contacts' solref and solimp
};

// The compiler, the options and the object's convex pieces as prisms, in the object's
// frame (metres).
void write_header_and_assets(Xml& x, const Scene& s, const std::vector<Polygon>& pieces) {
  const SimulationConfig& cfg = s.cfg;
  x << "<mujoco model=\"vgrasp\">\n"
    << "  <compiler angle=\"radian\" autolimits=\"true\" inertiafromgeom=\"auto\"/>\n"
    << "  <option timestep=\"" << cfg.timestep_s << "\" gravity=\"0 0 " << -kGravity
    << "\" cone=\"elliptic\" noslip_iterations=\"" << cfg.noslip_iterations << "\" integrator=\"Euler\"/>\n"
    << "  <size nconmax=\"150\" njmax=\"400\"/>\n";
  x << "  <asset>\n";
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    x << "    <mesh name=\"object_piece" << k << "\" vertex=\"";
    bool first = true;
    for (double z : {0.0, s.obj.height_mm * kMm})
      for (const Vec2& v : pieces[k]) {
        if (!first) x << "  ";
        x.nums({v.x() * kMm, v.y() * kMm, z});
        first = false;
      }
    x << "\"/>\n";
  }
  x << "  </asset>\n";
}

// One finger: three link bodies with their hinges and capsules, the fingertip sphere and
// its touch site.
void write_finger(Xml& x, const Scene& s, int f) {
  const HandGeometry& hand = s.hand;
  const SimulationConfig& cfg = s.cfg;
  const double tip_r = hand.tip_radius_mm * kMm;
  // The links' thickness (capsule radius): their inertia, and under realism their collisions.
  const double link_r = std::min(5.0, 0.75 * hand.tip_radius_mm) * kMm;
  const bool collide = s.real.link_collisions;
  // Collision bits: ideal, tips meet only the object; with link collisions, tips, links and
  // the palm also meet the table, each other (other fingers; MuJoCo skips parent-child) and
  // the object.
  const int tip_aff = collide ? (kBitTable | kBitTip | kBitLink) : 0;
  const int link_type = collide ? kBitLink : 0;
  const int link_aff = collide ? (kBitTable | kBitObject | kBitTip | kBitLink) : 0;
  const std::string& solver = s.solver;
  const FingerGeometry& g = hand.fingers[static_cast<std::size_t>(f)];
  auto joint = [&](int k, const char* axis) {
    const std::size_t kk = static_cast<std::size_t>(k);
    x << "<joint name=\"f" << f << "_q" << k << "\" type=\"hinge\" axis=\"" << axis << "\" range=\""
      << g.q_min[kk] - kJointStop_rad << ' ' << g.q_max[kk] + kJointStop_rad << "\" damping=\"" << cfg.joint_damping
      << "\" armature=\"" << kArmature_kg_m2 << "\"/>";
  };
  auto link = [&](int k) {
    x << "<geom name=\"f" << f << "_link" << k << "\" type=\"capsule\" fromto=\"0 0 0 "
      << g.link_mm[static_cast<std::size_t>(k - 1)] * kMm << " 0 0\" size=\"" << link_r << "\" mass=\"" << s.link_m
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
    << "\" mass=\"0\" priority=\"2\" condim=\"4\" friction=\"" << s.obj.friction << ' ' << kTorsionalFriction_m
    << " 0\" contype=\"" << kBitTip << "\" conaffinity=\"" << tip_aff << "\" " << solver << "/>\n"
    << "            <site name=\"f" << f << "_touch\" type=\"sphere\" pos=\"" << l3 << " 0 0\" size=\""
    << kTouchSiteScale * tip_r << "\"/>\n"
    << "          </body>\n        </body>\n      </body>\n";
}

// The hand: the palm on the arm's vertical slide; finger bases in the palm's plane.
void write_hand(Xml& x, const Scene& s) {
  const HandGeometry& hand = s.hand;
  const double arm_damping = 2.0 * std::sqrt(s.cfg.arm_kp * s.hand_mass);  // critical, hand alone
  const bool collide = s.real.link_collisions;
  const double palm_z = (hand.base_height_mm + hand.tip_plane_height_mm) * kMm;
  x << "    <body name=\"palm\" pos=\"0 0 " << palm_z << "\">\n"
    << "      <joint name=\"lift\" type=\"slide\" axis=\"0 0 1\" damping=\"" << arm_damping << "\"/>\n"
    << "      <geom name=\"palm\" type=\"box\" size=\"0.03 0.03 0.005\" pos=\"0 0 0.01\" mass=\"" << kPalmMass_kg
    << "\" contype=\"0\" conaffinity=\"" << (collide ? kBitObject | kBitTable : 0) << "\"/>\n";
  for (int f = 0; f < 4; ++f) write_finger(x, s, f);
  x << "    </body>\n";
}

// The object: a free body, frame at the outline's centroid on the bottom face.
void write_object(Xml& x, const Scene& s, const Polygon& outline_local, const std::vector<Polygon>& pieces,
                  const PrismMassProperties& mp) {
  const SceneObject& obj = s.obj;
  const PlantRealism& real = s.real;
  const std::string& solver = s.solver;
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
        << "\" mass=\"0\" condim=\"3\" contype=\"" << kBitFoot << "\" conaffinity=\"" << kBitTable << "\" " << solver
        << "/>\n";
  }
  x << "    </body>\n";
}

// Servos: the arm carries the hand's weight as a feed-forward term (biasprm[0]), so the
// lift reading is the set-point when nothing is held; joints are plain position servos.
// Then the fingertips' touch sensors.
void write_actuators_and_sensors(Xml& x, const Scene& s) {
  const SimulationConfig& cfg = s.cfg;
  x << "  <actuator>\n"
    << "    <general name=\"lift\" joint=\"lift\" ctrlrange=\"0 " << kLiftMax_mm * kMm
    << "\" gaintype=\"fixed\" gainprm=\"" << cfg.arm_kp << "\" biastype=\"affine\" biasprm=\"" << s.hand_mass * kGravity
    << ' ' << -cfg.arm_kp << " 0\"/>\n";
  for (int f = 0; f < 4; ++f) {
    const FingerGeometry& g = s.hand.fingers[static_cast<std::size_t>(f)];
    const double kp = s.real.servo_kp[static_cast<std::size_t>(f)];
    for (int k = 0; k < 4; ++k)
      x << "    <position name=\"f" << f << "_q" << k << "\" joint=\"f" << f << "_q" << k << "\" kp=\""
        << (kp > 0 ? kp : cfg.servo_kp) << "\" ctrlrange=\"" << g.q_min[static_cast<std::size_t>(k)] << ' '
        << g.q_max[static_cast<std::size_t>(k)] << "\"/>\n";
  }
  x << "  </actuator>\n  <sensor>\n";
  for (int f = 0; f < 4; ++f) x << "    <touch name=\"f" << f << "_touch\" site=\"f" << f << "_touch\"/>\n";
  x << "  </sensor>\n</mujoco>\n";
}

}  // namespace

std::string build_mjcf(const HandGeometry& hand, const SceneObject& obj, const Polygon& outline_local,
                       const std::vector<Polygon>& pieces, const PrismMassProperties& mp, const SimulationConfig& cfg,
                       const PlantRealism& real) {
  const double link_m = cfg.link_mass_g * kG;
  // Contact parameters. Priority decides which geom's friction, condim, solref and solimp
  // a pair uses: the table (1) over the object (0) for object-table contacts, the tips (2)
  // over the object for grasp contacts. The tips carry the object's friction coefficient.
  Xml contact;
  contact << "solref=\"" << cfg.contact_timeconst_s << " 1\" solimp=\"0.9 0.95 0.001\"";
  const Scene s{hand, obj, cfg, real, link_m, kPalmMass_kg + 4 * 3 * link_m, contact.str()};
  const double table_mu = real.table_friction > 0 ? real.table_friction : cfg.table_friction;
  Xml x;
  write_header_and_assets(x, s, pieces);
  x << "  <worldbody>\n"
    << "    <geom name=\"table\" type=\"plane\" size=\"0.5 0.5 0.01\" priority=\"1\" condim=\"3\" friction=\""
    << table_mu << " 0.005 0.0001\" contype=\"" << kBitTable << "\" conaffinity=\"0\" " << s.solver << "/>\n";
  write_hand(x, s);
  write_object(x, s, outline_local, pieces, mp);
  x << "  </worldbody>\n";
  write_actuators_and_sensors(x, s);
  return x.str();
}

}  // namespace vgrasp
