#include "rc3d/sim/server/monitor.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace rc3d::sim::server {

// ---------------------------------------------------------------- game predicates

std::string monitor_number(double value) {
  std::ostringstream out;
  out << value;  // default stream format, precision 6, as the real server
  return out.str();
}

namespace {

void append_pred(std::string& out, std::string_view name, std::string_view value) {
  out += '(';
  out += name;
  out += ' ';
  out += value;
  out += ')';
}

void append_changes(const MonitorGameInfo& info, MonitorGameSent& sent, std::string& out,
                    bool full) {
  append_pred(out, "time", monitor_number(info.game_time_s));
  if (!info.team_left.empty() && (full || !sent.team_left)) {
    append_pred(out, "team_left", info.team_left);
    sent.team_left = true;
  }
  if (!info.team_right.empty() && (full || !sent.team_right)) {
    append_pred(out, "team_right", info.team_right);
    sent.team_right = true;
  }
  if (full || sent.half != info.half) append_pred(out, "half", std::to_string(info.half));
  if (full || sent.score_left != info.score_left)
    append_pred(out, "score_left", std::to_string(info.score_left));
  if (full || sent.score_right != info.score_right)
    append_pred(out, "score_right", std::to_string(info.score_right));
  const int pm = static_cast<int>(info.play_mode);
  if (full || sent.play_mode != pm) append_pred(out, "play_mode", std::to_string(pm));
  sent.half = info.half;
  sent.score_left = info.score_left;
  sent.score_right = info.score_right;
  sent.play_mode = pm;
}

}  // namespace

std::string monitor_game_full(const MonitorGameInfo& info, MonitorGameSent& sent) {
  // Rule constants in the real server's order (naosoccersim.rb values, §8).
  std::string out =
      "((FieldLength 30)(FieldWidth 20)(FieldHeight 40)(GoalWidth 2.1)(GoalDepth 0.6)"
      "(GoalHeight 0.8)(BorderSize 0)(FreeKickDistance 2)(WaitBeforeKickOff 30)"
      "(AgentRadius 0.4)(BallRadius 0.042)(BallMass 0.026)(RuleGoalPauseTime 3)"
      "(RuleKickInPauseTime 1)(RuleHalfTime 300)(PassModeMinOppBallDist 1)"
      "(PassModeDuration 4)(play_modes";
  for (const auto name : parser::kPlayModeNames) {
    out += ' ';
    out += name;
  }
  out += ')';
  append_changes(info, sent, out, true);
  out += ')';
  return out;
}

std::string monitor_game_update(const MonitorGameInfo& info, MonitorGameSent& sent) {
  std::string out = "(";
  append_changes(info, sent, out, false);
  out += ')';
  return out;
}

// ---------------------------------------------------------------- scene graph

std::array<double, 16> slt_matrix(const Pose& pose) {
  std::array<double, 16> m{};
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m[static_cast<std::size_t>(4 * c + r)] = pose.R_world_body(r, c);
  m[12] = pose.p_world_m.x();
  m[13] = pose.p_world_m.y();
  m[14] = pose.p_world_m.z();
  m[15] = 1.0;
  return m;
}

namespace {

void append_slt(std::string& out, const std::array<double, 16>& m) {
  out += "(SLT";
  for (double v : m) {
    out += ' ';
    out += monitor_number(v);
  }
  out += ')';
}

// The static part of the real tree (line 1 of monitor.txt), trimmed to what a
// viewer draws: lights, field, skybox, goals.
constexpr std::string_view kStaticFull =
    "(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 -10 10 10 1)(nd Light (setDiffuse 1 1 1 1) "
    "(setAmbient 0.8 0.8 0.8 1) (setSpecular 0.1 0.1 0.1 1)))"
    "(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 10 -10 10 1)(nd Light (setDiffuse 1 1 1 1) "
    "(setAmbient 0 0 0 1) (setSpecular 0.1 0.1 0.1 1)))"
    "(nd TRF (SLT -1 -8.74228e-08 -3.82137e-15 0 0 -4.37114e-08 1 0 -8.74228e-08 1 "
    "4.37114e-08 -0 0 0 0 1)(nd StaticMesh (setVisible 1) (load models/naosoccerfield.obj) "
    "(sSc 2.5 1 2.5)(resetMaterials None_rcs-naofield.png)))"
    "(nd TRF (SLT -1 -8.74228e-08 -3.82137e-15 0 0 -4.37114e-08 1 0 -8.74228e-08 1 "
    "4.37114e-08 -0 0 0 0 1)(nd StaticMesh (setVisible 1) (load models/skybox.obj) "
    "(sSc 10 10 10)(resetMaterials Material_skyrender_0001.tif Material_skyrender_0002.tif "
    "Material_skyrender_0003.tif Material_skyrender_0004.tif Material_skyrender_0005.tif "
    "Material_skyrender_0006.tif)))"
    "(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 -15.3 0 0.4 1)(nd TRF (SLT -4.37114e-08 1 "
    "4.37114e-08 0 0 -4.37114e-08 1 0 1 4.37114e-08 1.91069e-15 0 0.3 0 -0.4 1)(nd StaticMesh "
    "(setVisible 1) (setTransparent) (load models/leftsoccergoal.obj) (sSc 2.18 0.88 0.68)"
    "(resetMaterials naogoalnet yellow))))"
    "(nd TRF (SLT -1 -8.74228e-08 -0 -0 8.74228e-08 -1 0 0 0 0 1 0 15.3 0 0.4 1)(nd TRF (SLT "
    "-4.37114e-08 1 4.37114e-08 0 0 -4.37114e-08 1 0 1 4.37114e-08 1.91069e-15 0 0.3 0 -0.4 "
    "1)(nd StaticMesh (setVisible 1) (setTransparent) (load models/rightsoccergoal.obj) (sSc "
    "2.18 0.88 0.68)(resetMaterials naogoalnet sky-blue))))";
constexpr std::string_view kStaticUpdate =
    "(nd(nd))(nd(nd))(nd(nd StaticMesh))(nd(nd StaticMesh))(nd(nd(nd StaticMesh)))"
    "(nd(nd(nd StaticMesh)))";
// Rotation of the NAO body/head meshes inside their body TRF (from the real tree).
constexpr std::string_view kMeshTurn =
    "(SLT -1 3.82137e-15 8.74228e-08 -0 8.74228e-08 4.37114e-08 1 0 0 1 -4.37114e-08 0 0 0 0 "
    "1)";

/// The team material of a robot's meshes. Before its init (no team yet) the stock
/// tree keeps the meshes' own placeholders matTeam and matNum (its init effector
/// replaces them), which log players skip; RoboViz crashes on a matNum0.
std::string side_material(Team team) {
  if (team == Team::kNone) return "matTeam";
  return team == Team::kRight ? "matRight" : "matLeft";
}

std::string number_material(const MonitorRobot& robot) {
  if (robot.team == Team::kNone) return "matNum";
  return "matNum" + std::to_string(robot.unum);
}

/// The visual of one body: (nd ...) nodes appended after its SLT. `update` says
/// whether to write the empty update form.
void append_body_visual(std::string& out, const MonitorRobot& robot, nao::BodyId body,
                        bool update) {
  using B = nao::BodyId;
  const std::string type = std::to_string(static_cast<int>(robot.type));
  const std::string side = side_material(robot.team);
  const std::string num = number_material(robot);
  auto mesh = [&](std::string_view file, std::string_view scale, const std::string& materials,
                  bool turned) {
    if (update) {
      out += turned ? "(nd(nd StaticMesh))" : "(nd StaticMesh)";
      return;
    }
    if (turned) {
      out += "(nd TRF ";
      out += kMeshTurn;
    }
    out += "(nd StaticMesh (setVisible 1) (load ";
    out += file;
    out += ") (sSc ";
    out += scale;
    out += ")(resetMaterials ";
    out += materials;
    out += "))";
    if (turned) out += ')';
  };
  auto sphere = [&](std::string_view material) {
    if (update) {
      out += "(nd SMN)";
      return;
    }
    out += "(nd SMN (setVisible 1) (load StdUnitSphere) (sSc 0.01 0.01 0.01) (sMat ";
    out += material;
    out += "))";
  };
  switch (body) {
    case B::kTorso:
      mesh("models/naobody" + type + ".obj", "0.1 0.1 0.1",
           num + " " + side + " matType" + type + " naowhite", true);
      break;
    case B::kNeck:
      if (update) {
        out += "(nd SMN)";
      } else {
        out +=
            "(nd SMN (setVisible 1) (load StdCapsule 0.015 0.08) (sSc 1 1 1) (sMat "
            "matDarkGrey))";
      }
      break;
    case B::kHead:
      mesh("models/naohead.obj", "0.1 0.1 0.1", side + " naoblack naogrey naowhite", true);
      break;
    case B::kRUpperArm:
      mesh("models/rupperarm" + type + ".obj", "0.07 0.07 0.07",
           side + " matType" + type + " naowhite", false);
      break;
    case B::kLUpperArm:
      mesh("models/lupperarm" + type + ".obj", "0.07 0.07 0.07",
           side + " matType" + type + " naowhite", false);
      break;
    case B::kRLowerArm:
      mesh("models/rlowerarm.obj", "0.05 0.05 0.05", side + " naowhite", false);
      break;
    case B::kLLowerArm:
      mesh("models/llowerarm.obj", "0.05 0.05 0.05", side + " naowhite", false);
      break;
    case B::kRThigh:
      mesh("models/rthigh.obj", "0.07 0.07 0.07", num + " " + side + " naowhite", false);
      break;
    case B::kLThigh:
      mesh("models/lthigh.obj", "0.07 0.07 0.07", side + " naowhite", false);
      break;
    case B::kRShank:
      mesh("models/rshank" + type + ".obj", "0.08 0.08 0.08",
           side + " matType" + type + " naowhite", false);
      break;
    case B::kLShank:
      mesh("models/lshank" + type + ".obj", "0.08 0.08 0.08",
           side + " matType" + type + " naowhite", false);
      break;
    case B::kRFoot:
      mesh("models/rfoot.obj", "0.08 0.08 0.08", side + " naowhite", false);
      break;
    case B::kLFoot:
      mesh("models/lfoot.obj", "0.08 0.08 0.08", side + " naowhite", false);
      break;
    case B::kRAnkle:
    case B::kLAnkle:
      sphere("matRed");
      break;
    default:
      sphere("matYellow");
      break;
  }
}

bool changed(const std::array<double, 16>& a, const std::array<double, 16>& b) {
  for (std::size_t i = 0; i < 16; ++i)
    if (std::abs(a[i] - b[i]) > 0.005) return true;
  return false;
}

int robot_key(const MonitorRobot& robot) {
  return static_cast<int>(robot.team) * 100 + robot.unum;
}

Pose ball_pose(const Eigen::Vector3d& p) {
  Pose pose;
  pose.p_world_m = p;
  return pose;
}

}  // namespace

bool MonitorSceneWriter::same_structure(const MonitorScene& scene) const {
  if (scene.robots.size() != shape_.size()) return false;
  for (std::size_t i = 0; i < shape_.size(); ++i) {
    if (shape_[i].first != robot_key(scene.robots[i]) ||
        shape_[i].second != static_cast<int>(scene.robots[i].bodies.size()))
      return false;
  }
  return true;
}

std::string MonitorSceneWriter::full(const MonitorScene& scene) {
  last_.clear();
  shape_.clear();
  std::string out = "(";
  out += kStaticFull;
  const auto ball = slt_matrix(ball_pose(scene.ball_world_m));
  last_.push_back(ball);
  out += "(nd TRF ";
  append_slt(out, ball);
  out +=
      "(nd StaticMesh (setVisible 1) (load models/soccerball.obj) (sSc 0.042 0.042 0.042)"
      "(resetMaterials soccerball_rcs-soccerball.png)))";
  for (const auto& robot : scene.robots) {
    shape_.emplace_back(robot_key(robot), static_cast<int>(robot.bodies.size()));
    out += "(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1)";
    for (std::size_t b = 0; b < robot.bodies.size(); ++b) {
      const auto m = slt_matrix(robot.bodies[b]);
      last_.push_back(m);
      out += "(nd TRF ";
      append_slt(out, m);
      append_body_visual(out, robot, static_cast<nao::BodyId>(b), false);
      out += ')';
    }
    out += ')';
  }
  out += ')';
  return out;
}

std::string MonitorSceneWriter::update(const MonitorScene& scene) {
  std::string out = "(";
  out += kStaticUpdate;
  std::size_t k = 0;
  auto transform = [&](const Pose& pose) {
    const auto m = slt_matrix(pose);
    out += "(nd";
    if (k < last_.size() && changed(m, last_[k])) {
      out += ' ';
      append_slt(out, m);
      last_[k] = m;
    }
    ++k;
  };
  transform(ball_pose(scene.ball_world_m));
  out += "(nd StaticMesh))";
  for (const auto& robot : scene.robots) {
    out += "(nd";
    for (std::size_t b = 0; b < robot.bodies.size(); ++b) {
      transform(robot.bodies[b]);
      append_body_visual(out, robot, static_cast<nao::BodyId>(b), true);
      out += ')';
    }
    out += ')';
  }
  out += ')';
  return out;
}

// ---------------------------------------------------------------- rc3dGT stream

namespace {

void append_fixed(std::string& out, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, " %.6f", value);
  out += buffer;
}

void append_vec(std::string& out, const Eigen::Vector3d& v) {
  append_fixed(out, v.x());
  append_fixed(out, v.y());
  append_fixed(out, v.z());
}

void append_foot(std::string& out, std::string_view name, const FootTruth& foot) {
  out += " (";
  out += name;
  append_vec(out, foot.pose.p_world_m);
  const auto& R = foot.pose.R_world_body;
  append_fixed(out, std::atan2(R(1, 1), R(0, 1)));  // yaw of the foot's forward axis
  out += foot.in_contact ? " 1)" : " 0)";
}

}  // namespace

std::string ground_truth_message(double sim_time_s, const std::vector<GroundTruthEntry>& agents,
                                 const Eigen::Vector3d& ball_world_m) {
  std::string out = "(rc3dGT (t";
  append_fixed(out, sim_time_s);
  out += ')';
  for (const auto& agent : agents) {
    out += " (agent (team ";
    out += team_wire_name(agent.team);
    out += ") (unum ";
    out += std::to_string(agent.unum);
    out += ") (torso";
    append_vec(out, agent.truth.torso.p_world_m);
    Eigen::Quaterniond q(agent.truth.torso.R_world_body);
    q.normalize();
    if (q.w() < 0) q.coeffs() = -q.coeffs();  // one sign, for stable diffs
    append_fixed(out, q.w());
    append_fixed(out, q.x());
    append_fixed(out, q.y());
    append_fixed(out, q.z());
    out += ") (com";
    append_vec(out, agent.truth.com_world_m);
    out += ')';
    append_foot(out, "lfoot", agent.truth.left_foot);
    append_foot(out, "rfoot", agent.truth.right_foot);
    out += ')';
  }
  out += " (ball";
  append_vec(out, ball_world_m);
  out += "))";
  return out;
}

std::string_view ground_truth_log_header() {
  return "cycle,time_s,game_time_s,play_mode,team,unum,torso_x,torso_y,torso_z,"
         "torso_qw,torso_qx,torso_qy,torso_qz,com_x,com_y,com_z,lfoot_x,lfoot_y,"
         "lfoot_z,lfoot_contact,rfoot_x,rfoot_y,rfoot_z,rfoot_contact,ball_x,"
         "ball_y,ball_z\n";
}

std::string ground_truth_log_rows(std::uint64_t cycle, double sim_time_s, double game_time_s,
                                  PlayMode play_mode, const std::vector<GroundTruthEntry>& agents,
                                  const Eigen::Vector3d& ball) {
  std::string out;
  char buffer[512];
  for (const auto& e : agents) {
    const auto& t = e.truth;
    Eigen::Quaterniond q(t.torso.R_world_body);
    q.normalize();
    std::snprintf(buffer, sizeof buffer,
                  "%llu,%.2f,%.2f,%s,%s,%d,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,"
                  "%.6f,%.6f,%.6f,%d,%.6f,%.6f,%.6f,%d,%.6f,%.6f,%.6f\n",
                  static_cast<unsigned long long>(cycle), sim_time_s, game_time_s,
                  std::string(to_string(play_mode)).c_str(),
                  std::string(team_wire_name(e.team)).c_str(), e.unum, t.torso.p_world_m.x(),
                  t.torso.p_world_m.y(), t.torso.p_world_m.z(), q.w(), q.x(), q.y(), q.z(),
                  t.com_world_m.x(), t.com_world_m.y(), t.com_world_m.z(),
                  t.left_foot.pose.p_world_m.x(), t.left_foot.pose.p_world_m.y(),
                  t.left_foot.pose.p_world_m.z(), t.left_foot.in_contact ? 1 : 0,
                  t.right_foot.pose.p_world_m.x(), t.right_foot.pose.p_world_m.y(),
                  t.right_foot.pose.p_world_m.z(), t.right_foot.in_contact ? 1 : 0, ball.x(),
                  ball.y(), ball.z());
    out += buffer;
  }
  return out;
}

}  // namespace rc3d::sim::server
