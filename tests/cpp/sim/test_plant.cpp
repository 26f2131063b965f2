// The MuJoCo plant: the paper objects' convex decomposition (the decomposition's own tests
// are in core/test_geometry.cpp), prism mass properties, the generated scene
// against the kinematics, servo tracking, touch, a squeeze-and-lift, determinism.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "../test_support.h"
#include "core/errors.h"
#include "sim/objects.h"
#include "sim/plant.h"

using namespace vgrasp;

namespace {

bool inside_convex(const Polygon& piece, const Vec2& p) {
  for (std::size_t i = 0; i < piece.size(); ++i)
    if (cross(piece[i], piece[(i + 1) % piece.size()], p) < -1e-9) return false;
  return true;
}

SceneObject paper_object(const std::string& name) { return scene_object(object_spec(name), SimulationConfig{}); }

/// Steps the plant for `seconds`.
void run(Plant& plant, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / plant.timestep_s()));
  for (int i = 0; i < n; ++i) plant.step();
}

double rotation_angle_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() * 180.0 / test::kPi;
}

/// Where the tip is, by the kinematics, for the plant's current joint readings.
Eigen::Vector3d kinematic_tip(const Plant& plant, const HandKinematics& kin, int f) {
  return kin.finger(f).forward(plant.joint_positions(f)) +
         Eigen::Vector3d(0, 0, plant.hand().tip_plane_height_mm + plant.lift_mm());
}

}  // namespace

// --- convex decomposition ---------------------------------------------------------------

TEST(ConvexDecomposition, PaperObjects) {
  for (const std::string& name : object_names()) {
    SCOPED_TRACE(name);
    const Polygon outline = object_spec(name).outline_mm;
    const std::vector<Polygon> pieces = convex_decomposition(outline);
    ASSERT_FALSE(pieces.empty());
    double area = 0;
    for (const Polygon& piece : pieces) {
      ASSERT_GE(piece.size(), 3u);
      EXPECT_GT(signed_area(piece), 0.0) << "a piece is not counter-clockwise (positive)";
      for (std::size_t i = 0; i < piece.size(); ++i) {
        const std::size_t n = piece.size();
        EXPECT_GE(cross(piece[(i + n - 1) % n], piece[i], piece[(i + 1) % n]), -1e-9) << "a piece is not convex";
      }
      area += signed_area(piece);
    }
    EXPECT_NEAR(area, std::abs(signed_area(outline)), 1e-9 * std::abs(signed_area(outline)));
    // The pieces tile the outline: a grid of sample points is inside some piece exactly
    // when it is inside the outline (points on a boundary are skipped).
    const Box bb = bounding_box(outline);
    int inside = 0;
    for (double x = bb.x0 - 1.3; x <= bb.x1 + 1.3; x += 1.7)
      for (double y = bb.y0 - 1.1; y <= bb.y1 + 1.1; y += 1.9) {
        const Vec2 p(x, y);
        if (distance_to_polyline(outline, p) < 1e-6) continue;
        int covering = 0;
        for (const Polygon& piece : pieces) covering += inside_convex(piece, p) ? 1 : 0;
        if (point_in_polygon(outline, p)) {
          ++inside;
          EXPECT_GE(covering, 1) << "(" << x << ", " << y << ") not covered";
        } else {
          EXPECT_EQ(covering, 0) << "(" << x << ", " << y << ") outside the outline but covered";
        }
      }
    EXPECT_GT(inside, 100);
  }
  // Convex outlines stay whole; the concave ones split into few pieces.
  for (const char* convex : {"circle", "hexagon", "pentagon", "pie_slice", "square", "trapezoid", "triangle"})
    EXPECT_EQ(convex_decomposition(object_spec(convex).outline_mm).size(), 1u) << convex;
  const std::size_t cross_pieces = convex_decomposition(object_spec("cross").outline_mm).size();
  EXPECT_GE(cross_pieces, 3u);
  EXPECT_LE(cross_pieces, 6u);
  const std::size_t star_pieces = convex_decomposition(object_spec("star").outline_mm).size();
  EXPECT_GE(star_pieces, 3u);
  EXPECT_LE(star_pieces, 8u);
}

// --- mass properties ----------------------------------------------------------------------

TEST(PlantPrismMassProperties, BoxClosedForm) {
  const double a = 40, b = 16, h = 25, m = 50;  // mm, g
  const Vec2 off(7, -3);
  const Polygon box = {off + Vec2(-a / 2, -b / 2), off + Vec2(a / 2, -b / 2), off + Vec2(a / 2, b / 2),
                       off + Vec2(-a / 2, b / 2)};
  const PrismMassProperties p = prism_mass_properties(box, h, m);
  EXPECT_NEAR(p.mass_kg, 0.05, 1e-15);
  EXPECT_NEAR((p.centre_of_mass_mm - Eigen::Vector3d(7, -3, 12.5)).norm(), 0.0, 1e-9);
  const double k = m * 1e-3 / 12.0 * 1e-6;  // kg m^2 per mm^2
  Eigen::Matrix3d expect = Eigen::Vector3d(k * (b * b + h * h), k * (a * a + h * h), k * (a * a + b * b)).asDiagonal();
  EXPECT_LT((p.inertia_kg_m2 - expect).norm(), 1e-12 * expect.norm());
  // Rotated by 30 degrees (and listed clockwise): I' = R I R^T.
  const Eigen::Rotation2Dd r(0.5236);
  Polygon turned;
  for (auto it = box.rbegin(); it != box.rend(); ++it) turned.push_back(r * (*it - off));
  const PrismMassProperties q = prism_mass_properties(turned, h, m);
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  R.topLeftCorner<2, 2>() = r.toRotationMatrix();
  EXPECT_LT((q.inertia_kg_m2 - R * expect * R.transpose()).norm(), 1e-12 * expect.norm());
  EXPECT_LT(q.centre_of_mass_mm.head<2>().norm(), 1e-9);
  EXPECT_THROW(prism_mass_properties(box, 0.0, m), InputError);
  EXPECT_THROW(prism_mass_properties(box, h, -1.0), InputError);
}

TEST(PlantPrismMassProperties, PiecesAddUpByParallelAxes) {
  // The cross from its convex pieces (parallel axis theorem) equals the whole outline's.
  const ObjectSpec spec = object_spec("cross");
  const PrismMassProperties whole = prism_mass_properties(spec.outline_mm, spec.height_mm, spec.mass_g);
  const double total_area = std::abs(signed_area(spec.outline_mm));
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (const Polygon& piece : convex_decomposition(spec.outline_mm)) {
    const double mass_g = spec.mass_g * signed_area(piece) / total_area;
    const PrismMassProperties p = prism_mass_properties(piece, spec.height_mm, mass_g);
    const Eigen::Vector3d d = (p.centre_of_mass_mm - whole.centre_of_mass_mm) * 1e-3;
    sum += p.inertia_kg_m2 + p.mass_kg * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  EXPECT_LT((sum - whole.inertia_kg_m2).norm(), 1e-12 * whole.inertia_kg_m2.norm());
}

// --- the plant ------------------------------------------------------------------------------

namespace {

/// A grasp contact for the smoke tests: finger, point on the outline (object frame) and the
/// outward normal there.
struct TestContact {
  int finger;
  Vec2 point, normal;
};

/// Moves the fingers of `contacts` to targets `depth_mm` inside the object along the
/// inward normal: first to a point 8 mm outside the contact at ~50 mm/s, then in along the
/// normal at 20 mm/s. Fingers not listed keep their start posture.
void squeeze(Plant& plant, const HandKinematics& kin, const std::vector<TestContact>& contacts, double depth_mm) {
  const double r = plant.hand().tip_radius_mm;
  const Vec2 at = plant.object().position_mm;
  std::vector<Vec2> from, pre, goal;
  double longest = 0;
  for (const TestContact& c : contacts) {
    const Eigen::Vector3d tip = plant.fingertip_world_mm(c.finger);
    from.emplace_back(tip.x(), tip.y());
    pre.push_back(at + c.point + (r + 8.0) * c.normal);
    goal.push_back(at + c.point + (r - depth_mm) * c.normal);
    longest = std::max(longest, (pre.back() - from.back()).norm());
  }
  auto move = [&](const std::vector<Vec2>& a, const std::vector<Vec2>& b, double seconds) {
    const int n = static_cast<int>(std::lround(seconds / plant.timestep_s()));
    for (int i = 1; i <= n; ++i) {
      const double s = static_cast<double>(i) / n;
      for (std::size_t k = 0; k < contacts.size(); ++k) {
        JointVec q{};
        ASSERT_TRUE(kin.finger(contacts[k].finger).inverse(a[k] + s * (b[k] - a[k]), q))
            << "finger " << contacts[k].finger << " cannot reach its test contact";
        plant.set_joint_targets(contacts[k].finger, q);
      }
      plant.step();
    }
  };
  move(from, pre, std::max(0.2, longest / 50.0));
  move(pre, goal, (8.0 + depth_mm) / 20.0);
  run(plant, 0.3);
}

/// Penetration of fingertip f into the object's side, mm (positive: overlapping).
double penetration_mm(const Plant& plant, int f) {
  const Eigen::Vector3d tip = plant.fingertip_world_mm(f);
  Polygon bottom;
  for (const Eigen::Vector3d& v : plant.object_bottom_world()) bottom.emplace_back(v.x(), v.y());
  const Vec2 t(tip.x(), tip.y());
  const double d = distance_to_polyline(bottom, t);
  return plant.hand().tip_radius_mm - (point_in_polygon(bottom, t) ? -d : d);
}

void lift_and_hold(Plant& plant, double lift_mm, double speed_mm_s, double hold_s) {
  const int n = static_cast<int>(std::lround(lift_mm / speed_mm_s / plant.timestep_s()));
  for (int i = 1; i <= n; ++i) {
    plant.set_lift_mm(lift_mm * i / n);
    plant.step();
  }
  run(plant, hold_s);
}

double min_z(const std::vector<Eigen::Vector3d>& pts) {
  double z = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : pts) z = std::min(z, p.z());
  return z;
}

}  // namespace

TEST(Plant, LoadsEveryObjectAndItRests) {
  const HandGeometry hand = default_hand_geometry();
  for (const std::string& name : object_names()) {
    SCOPED_TRACE(name);
    SceneObject obj = paper_object(name);
    obj.position_mm = Vec2(3, -2);
    obj.yaw_rad = 0.3;
    Plant plant(hand, obj, SimulationConfig{});
    EXPECT_EQ(plant.time_s(), 0.0);
    EXPECT_NE(plant.mjcf().find("cone=\"elliptic\""), std::string::npos);
    const ObjectPose a = plant.object_pose();
    EXPECT_NEAR(a.position_mm.x(), 3.0, 0.05);
    EXPECT_NEAR(a.position_mm.y(), -2.0, 0.05);
    EXPECT_NEAR(a.position_mm.z(), 0.0, 0.1);  // resting on the table, soft contact
    EXPECT_NEAR(std::atan2(a.rotation(1, 0), a.rotation(0, 0)), 0.3, 1e-3);
    run(plant, 0.5);
    EXPECT_NEAR(plant.time_s(), 0.5, 1e-9);
    const ObjectPose b = plant.object_pose();
    EXPECT_LT((b.position_mm - a.position_mm).norm(), 0.2);
    EXPECT_LT(rotation_angle_deg(a.rotation, b.rotation), 0.5);
    // The faces: the outline at the pose, at the bottom and at the height.
    const std::vector<Eigen::Vector3d> bottom = plant.object_bottom_world(), top = plant.object_top_world();
    ASSERT_EQ(bottom.size(), obj.outline_mm.size());
    ASSERT_EQ(top.size(), obj.outline_mm.size());
    EXPECT_NEAR(min_z(bottom), 0.0, 0.1);
    EXPECT_NEAR(min_z(top), obj.height_mm, 0.1);
    const Eigen::Rotation2Dd yaw(0.3);
    for (std::size_t i = 0; i < bottom.size(); i += 7) {
      const Vec2 expect = obj.position_mm + yaw * obj.outline_mm[i];
      EXPECT_NEAR((bottom[i].head<2>() - expect).norm(), 0.0, 0.1);
    }
    // Fingers at rest at their start points in the tip plane, nothing touched.
    for (int f = 0; f < 4; ++f) {
      const Eigen::Vector3d tip = plant.fingertip_world_mm(f);
      EXPECT_NEAR((tip.head<2>() - hand.fingers[static_cast<std::size_t>(f)].start_mm).norm(), 0.0, 0.3);
      EXPECT_NEAR(tip.z(), hand.tip_plane_height_mm, 0.3);
      EXPECT_EQ(plant.contact_normal_force()[static_cast<std::size_t>(f)], 0.0);
    }
  }
}

namespace {
/// The plant's scene as MuJoCo reads it back from its MJCF text (nullptr and the reason in
/// `err` when it does not load).
mjModel* load_mjcf(const Plant& plant, std::string& err) {
  test::TempDir dir;
  const std::string path = dir.file("scene.xml");
  test::write_text(path, plant.mjcf());
  char buf[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, buf, sizeof buf);
  err = buf;
  return m;
}

/// The square parked 350 mm away, out of every finger's way.
SceneObject parked_square() {
  SceneObject obj = paper_object("square");
  obj.position_mm = Vec2(350, 0);
  return obj;
}
}  // namespace

TEST(Plant, FingertipsMatchTheKinematics) {
  // The MJCF's chains against FingerKinematics::forward, for postures over the joint ranges
  // and with the hand lifted. The object is parked out of the way.
  const HandGeometry hand = default_hand_geometry();
  const HandKinematics kin(hand);
  Plant plant(hand, parked_square(), SimulationConfig{});
  for (int f = 0; f < 4; ++f) EXPECT_LT((plant.fingertip_world_mm(f) - kinematic_tip(plant, kin, f)).norm(), 0.3);
  const double fractions[][4] = {
      {0.5, 0.3, 0.4, 0.5}, {0.1, 0.8, 0.2, 0.9}, {0.9, 0.1, 0.9, 0.1}, {0.3, 0.6, 0.7, 0.2}};
  double lift = 0;
  for (const auto& fr : fractions) {
    for (int f = 0; f < 4; ++f) {
      const FingerGeometry& g = hand.fingers[static_cast<std::size_t>(f)];
      JointVec q{};
      for (std::size_t k = 0; k < 4; ++k)
        q[k] = g.q_min[k] + fr[(k + static_cast<std::size_t>(f)) % 4] * (g.q_max[k] - g.q_min[k]);
      plant.set_joint_targets(f, q);
    }
    lift += 7;
    plant.set_lift_mm(lift);
    run(plant, 0.4);
    EXPECT_NEAR(plant.lift_mm(), lift, 0.05);
    for (int f = 0; f < 4; ++f) {
      SCOPED_TRACE(f);
      EXPECT_LT((plant.fingertip_world_mm(f) - kinematic_tip(plant, kin, f)).norm(), 0.3);
    }
  }
}

TEST(Plant, ServosTrackWithoutOscillation) {
  const HandGeometry hand = default_hand_geometry();
  const HandKinematics kin(hand);
  Plant plant(hand, parked_square(), SimulationConfig{});
  constexpr double kDeg = test::kPi / 180.0;
  // Holding against gravity: the start postures, and the worst case (finger horizontal).
  for (int f = 0; f < 4; ++f) {
    JointVec q{};
    ASSERT_TRUE(kin.finger(f).inverse(hand.fingers[static_cast<std::size_t>(f)].start_mm, q));
    const JointVec r = plant.joint_positions(f);
    for (std::size_t k = 0; k < 4; ++k)
      EXPECT_LT(std::abs(r[k] - q[k]), 0.3 * kDeg) << "finger " << f << " joint " << k;
  }
  plant.set_joint_targets(1, JointVec{0, 0, 0, 0});
  run(plant, 0.5);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_LT(std::abs(plant.joint_positions(1)[k]), 0.3 * kDeg) << "joint " << k;
  // A step of 0.2 rad on the proximal flexion: settles within 0.1 s, overshoots < 5 %.
  const JointVec comfort = hand.fingers[2].q_comfort;
  plant.set_joint_targets(2, comfort);
  run(plant, 0.5);
  const double q1 = plant.joint_positions(2)[1];
  JointVec stepped = comfort;
  stepped[1] += 0.2;
  plant.set_joint_targets(2, stepped);
  double peak = -1;
  for (int i = 0; i < 300; ++i) {
    plant.step();
    peak = std::max(peak, plant.joint_positions(2)[1] - q1);
    if (i == 100) {
      EXPECT_NEAR(plant.joint_positions(2)[1] - q1, 0.2, 0.01);
    }
  }
  EXPECT_LT(peak, 0.2 * 1.05);
  // A fingertip ramp of 30 mm at 50 mm/s in the tip plane: small lag, no overshoot.
  const Vec2 a = hand.fingers[0].start_mm;
  const Vec2 dir = (kin.finger(0).range_centre() - a).normalized();
  const int n = static_cast<int>(std::lround(30.0 / 50.0 / plant.timestep_s()));
  double lag = 0, overshoot = 0;
  for (int i = 1; i <= n + 300; ++i) {
    const Vec2 target = a + std::min(1.0, static_cast<double>(i) / n) * 30.0 * dir;
    JointVec q{};
    ASSERT_TRUE(kin.finger(0).inverse(target, q));
    plant.set_joint_targets(0, q);
    plant.step();
    const Eigen::Vector3d tip = plant.fingertip_world_mm(0);
    if (i <= n)
      lag = std::max(lag, (tip.head<2>() - target).norm());
    else
      overshoot = std::max(overshoot, (tip.head<2>() - a).dot(dir) - 30.0);
    if (i == n + 300) {
      EXPECT_LT((tip.head<2>() - target).norm(), 0.3);
      EXPECT_NEAR(tip.z(), hand.tip_plane_height_mm, 0.3);
    }
  }
  EXPECT_LT(lag, 1.5);
  EXPECT_LT(overshoot, 0.1);
}

TEST(Plant, TouchIsQuietWhenFreeAndReadsAPress) {
  const HandGeometry hand = default_hand_geometry();
  const HandKinematics kin(hand);
  Plant plant(hand, paper_object("square"), SimulationConfig{});
  double quiet = 0;
  for (int i = 0; i < 200; ++i) {
    plant.step();
    for (double t : plant.touch()) {
      EXPECT_GE(t, 0.0);
      quiet = std::max(quiet, t);
    }
  }
  EXPECT_LT(quiet, 0.03);
  // The thumb presses the square's +y side, 2.5 mm deep.
  squeeze(plant, kin, {{0, Vec2(0, 21), Vec2(0, 1)}}, 2.5);
  const std::array<double, 4> force = plant.contact_normal_force();
  double touch0 = 0;
  for (int i = 0; i < 20; ++i) {
    plant.step();
    touch0 += plant.touch()[0] / 20;
  }
  EXPECT_GT(touch0, 0.05);
  EXPECT_NEAR(touch0, force[0], 0.1 * force[0] + 0.01);
  for (int f = 1; f < 4; ++f) EXPECT_LT(plant.touch()[static_cast<std::size_t>(f)], 0.03);
  EXPECT_LT(penetration_mm(plant, 0), 0.05 + 0.25 * force[0]);
}

TEST(Plant, SqueezeAndLift) {
  const HandGeometry hand = default_hand_geometry();
  const HandKinematics kin(hand);
  const double inr = 25.0 / std::sqrt(3.0);  // the triangle's inradius
  const Vec2 n_right(std::cos(-test::kPi / 6), std::sin(-test::kPi / 6)), n_left(-n_right.x(), n_right.y());
  const std::vector<std::pair<std::string, std::vector<TestContact>>> cases = {
      {"square", {{0, {0, 21}, {0, 1}}, {1, {21, -10}, {1, 0}}, {2, {0, -21}, {0, -1}}, {3, {-21, -10}, {-1, 0}}}},
      {"triangle", {{0, {0, inr}, {0, 1}}, {1, inr * n_right, n_right}, {3, inr * n_left, n_left}}}};
  for (const auto& [name, contacts] : cases) {
    SCOPED_TRACE(name);
    Plant plant(hand, paper_object(name), SimulationConfig{});
    squeeze(plant, kin, contacts, 2.5);
    for (const TestContact& c : contacts) {
      // The fingertip contact's compliance is about 0.2 mm/N (solref 5 ms).
      const double force = plant.contact_normal_force()[static_cast<std::size_t>(c.finger)];
      EXPECT_GT(force, 0.1) << "finger " << c.finger;
      EXPECT_LT(penetration_mm(plant, c.finger), 0.05 + 0.25 * force) << "finger " << c.finger;
    }
    lift_and_hold(plant, 40.0, 50.0, 0.5);
    EXPECT_GT(min_z(plant.object_bottom_world()), 35.0);
    EXPECT_NEAR(plant.lift_mm(), 40.0, 1.0);
    // Let go: the object drops back onto the table and stays there.
    for (const TestContact& c : contacts) {
      JointVec q{};
      ASSERT_TRUE(kin.finger(c.finger).inverse(hand.fingers[static_cast<std::size_t>(c.finger)].start_mm, q));
      plant.set_joint_targets(c.finger, q);
    }
    run(plant, 0.6);
    EXPECT_NEAR(min_z(plant.object_bottom_world()), 0.0, 0.3);
    EXPECT_LT(std::abs(plant.object_pose().rotation(2, 2) - 1.0), 1e-3) << "not upright";
  }
}

TEST(Plant, ObjectOnItsSideRestsOnTheTable) {
  // The table meets the object through support spheres at the corners of both faces; a
  // prism lying on a side face stands on them (loaded directly: the plant places objects upright).
  const Plant plant(default_hand_geometry(), paper_object("square"), SimulationConfig{});
  std::string err;
  mjModel* m = load_mjcf(plant, err);
  ASSERT_NE(m, nullptr) << err;
  mjData* d = mj_makeData(m);
  const int body = mj_name2id(m, mjOBJ_BODY, "object");
  const int adr = m->jnt_qposadr[m->body_jntadr[body]];
  // Turned 90 degrees about x: the y = -21 mm side face down, 1 mm above the table.
  d->qpos[adr + 2] = 0.022;
  d->qpos[adr + 3] = std::sqrt(0.5);
  d->qpos[adr + 4] = std::sqrt(0.5);
  d->qpos[adr + 5] = d->qpos[adr + 6] = 0.0;
  for (int i = 0; i < 500; ++i) mj_step(m, d);
  mj_kinematics(m, d);
  EXPECT_NEAR(d->xpos[3 * body + 2], 0.021, 0.3e-3);  // resting on the side face
  EXPECT_LT(std::abs(d->qvel[m->jnt_dofadr[m->body_jntadr[body]] + 2]), 1e-3);
  mj_deleteData(d);
  mj_deleteModel(m);
}

TEST(Plant, Deterministic) {
  const HandGeometry hand = default_hand_geometry();
  const HandKinematics kin(hand);
  auto trial = [&](std::uint64_t seed) {
    auto plant = std::make_unique<Plant>(hand, paper_object("square"), SimulationConfig{}, seed);
    squeeze(*plant, kin, {{0, {0, 21}, {0, 1}}, {2, {0, -21}, {0, -1}}}, 2.0);
    lift_and_hold(*plant, 10.0, 50.0, 0.1);
    return plant;
  };
  const auto a = trial(7), b = trial(7), c = trial(8);
  for (int f = 0; f < 4; ++f) {
    EXPECT_EQ(a->joint_positions(f), b->joint_positions(f));
    EXPECT_EQ(a->joint_positions(f), c->joint_positions(f)) << "the noise must not feed back into the physics";
  }
  EXPECT_EQ(a->touch(), b->touch());
  EXPECT_NE(a->touch(), c->touch());
  EXPECT_EQ(a->lift_mm(), b->lift_mm());
  EXPECT_EQ(a->object_pose().position_mm, b->object_pose().position_mm);
  EXPECT_EQ(a->object_pose().rotation, b->object_pose().rotation);
  EXPECT_EQ(a->contact_normal_force(), b->contact_normal_force());
  EXPECT_EQ(a->time_s(), b->time_s());
}

TEST(Plant, ContactPairsGetTheIntendedParameters) {
  // The generated model, loaded directly: object-table contacts carry the table's friction,
  // tip-object contacts the object's (and condim 4, the tip solref); tips never touch the table.
  const HandGeometry hand = default_hand_geometry();
  SimulationConfig cfg;
  cfg.table_friction = 0.3;
  SceneObject obj = paper_object("square");
  obj.friction = 0.7;
  const Plant plant(hand, obj, cfg);
  std::string err;
  mjModel* m = load_mjcf(plant, err);
  ASSERT_NE(m, nullptr) << err;
  mjData* d = mj_makeData(m);
  const int table = mj_name2id(m, mjOBJ_GEOM, "table"), obj_body = mj_name2id(m, mjOBJ_BODY, "object");
  const int free_adr = m->jnt_qposadr[m->body_jntadr[obj_body]];
  std::array<int, 4> tips{};
  for (int f = 0; f < 4; ++f)
    tips[static_cast<std::size_t>(f)] = mj_name2id(m, mjOBJ_GEOM, ("f" + std::to_string(f) + "_tip").c_str());
  struct Count {
    int tip_object = 0, object_table = 0, tip_table = 0;
  };
  auto classify = [&]() {
    mj_forward(m, d);
    Count n;
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& c = d->contact[i];
      auto is_tip = [&](int g) { return std::find(tips.begin(), tips.end(), g) != tips.end(); };
      const bool has_tip = is_tip(c.geom1) || is_tip(c.geom2);
      const bool has_table = c.geom1 == table || c.geom2 == table;
      const bool has_object = m->geom_bodyid[c.geom1] == obj_body || m->geom_bodyid[c.geom2] == obj_body;
      if (has_tip && has_object) {
        ++n.tip_object;
        EXPECT_DOUBLE_EQ(c.friction[0], 0.7);
        EXPECT_EQ(c.dim, 4);
        EXPECT_DOUBLE_EQ(c.solref[0], cfg.contact_timeconst_s);
      }
      if (has_table && has_object) {
        ++n.object_table;
        EXPECT_DOUBLE_EQ(c.friction[0], 0.3);
        EXPECT_DOUBLE_EQ(c.solref[0], cfg.contact_timeconst_s);
      }
      n.tip_table += has_tip && has_table ? 1 : 0;
    }
    return n;
  };
  // The hand lowered 15 mm (tips 3 mm into the table), the object 0.01 mm into the table.
  d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "lift")]] = -0.015;
  d->qpos[free_adr + 2] = -1e-5;
  Count n = classify();
  EXPECT_EQ(n.tip_object, 0);
  EXPECT_EQ(n.object_table, 4);  // the square stands on its four corners
  EXPECT_EQ(n.tip_table, 0);
  // The object raised off the table with its +y side 2 mm into the thumb's tip.
  d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "lift")]] = 0.0;
  mj_forward(m, d);
  const int site = mj_name2id(m, mjOBJ_SITE, "f0_touch");
  d->qpos[free_adr + 0] = d->site_xpos[3 * site + 0];
  d->qpos[free_adr + 1] = d->site_xpos[3 * site + 1] - 0.025;  // side at y + 21 mm, tip radius 6 mm
  d->qpos[free_adr + 2] = d->site_xpos[3 * site + 2] - 0.0125;
  n = classify();
  EXPECT_GT(n.tip_object, 0);
  EXPECT_EQ(n.object_table, 0);
  mj_deleteData(d);
  mj_deleteModel(m);
}

TEST(Plant, BadInput) {
  const HandGeometry hand = default_hand_geometry();
  SceneObject bad = paper_object("square");
  bad.outline_mm = {{-20, -20}, {20, 20}, {20, -20}, {-20, 20}};
  VG_EXPECT_THROW_MSG(Plant(hand, bad, SimulationConfig{}), InputError, "intersects itself");
  SceneObject flat = paper_object("square");
  flat.height_mm = 0;
  VG_EXPECT_THROW_MSG(Plant(hand, flat, SimulationConfig{}), InputError, "height");
  SceneObject slippery = paper_object("square");
  slippery.friction = -1;
  VG_EXPECT_THROW_MSG(Plant(hand, slippery, SimulationConfig{}), InputError, "friction");
  HandGeometry far = hand;
  far.fingers[2].start_mm = Vec2(0, -400);
  VG_EXPECT_THROW_MSG(Plant(far, paper_object("square"), SimulationConfig{}), Error, "middle");
}
