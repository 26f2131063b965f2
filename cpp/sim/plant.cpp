// The MuJoCo plant: the prism's mass properties, the scene loaded from its generated MJCF
// (sim/mjcf.h; the object's convex pieces from core/geometry.h), and the stepping and
// readings. docs/simulation.md describes the scene and why its contact settings are what
// they are.
#include "sim/plant.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/errors.h"
#include "core/rng.h"
#include "sim/mjcf.h"
#include "sim/objects.h"

namespace vgrasp {

namespace {

using mjcf::kG;
using mjcf::kLiftMax_mm;
using mjcf::kMm;
constexpr double kSettle_s = 0.25;  // the scene settles this long before time 0 (docs/simulation.md)

}  // namespace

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

SceneObject scene_object(const ObjectSpec& spec, const SimulationConfig& cfg, const Vec2& position_mm, double yaw_rad) {
  SceneObject o;
  o.outline_mm = spec.outline_mm;
  o.height_mm = cfg.object_height_mm.value_or(spec.height_mm);
  o.mass_g = cfg.object_mass_g.value_or(spec.mass_g);
  o.friction = cfg.object_friction.value_or(spec.friction);
  o.position_mm = position_mm;
  o.yaw_rad = yaw_rad;
  return o;
}

// --- loading -----------------------------------------------------------------------------------

namespace {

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
  double lag_alpha = 1.0;                                       // per step, 1 - exp(-dt / servo_lag_s)
  std::array<JointVec, 4> cmd{}, played{}, lagged{}, q_read{};  // true-angle set-points and readings
  std::array<double, 4> hyst{};                                 // the tactile play's output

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
    for (double z : {0.0, s.height_mm})
      lo = std::min(lo, (pose.position_mm + pose.rotation * Eigen::Vector3d(v.x(), v.y(), z)).z());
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
