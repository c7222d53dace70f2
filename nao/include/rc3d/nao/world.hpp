#pragma once
// The world of rcssserver3d 0.7.3 around the NAO, as data: contact surfaces,
// ODE world settings, field, goals, walls, ball and the vision perceptor's
// constants. Source: docs/nao-model.md §5.5-§8 and protocol.md §5.8, §6.2;
// section numbers below refer to nao-model.md unless marked "protocol".
//
// Frame: the world frame W of rc3d/nao/frames.hpp (x towards the right goal).
// Units: SI (m, kg, s, N).
// Standard library only: constexpr values (and the field lines, computed).

#include <array>
#include <cmath>
#include <limits>
#include <string_view>

namespace rc3d::nao {

/// A constexpr 3-vector (Eigen's are not constexpr).
struct Vec3 {
  double x = 0, y = 0, z = 0;
};

// ---- World and simulation settings (§7) ------------------------------------------

struct WorldSettings {
  static constexpr double kGravityZ_mps2 = -9.81;
  static constexpr double kStep_s = 0.02;  ///< one dWorldStep per cycle
  static constexpr double kCfm = 1e-5;     ///< dWorldSetCFM
  static constexpr double kContactSurfaceLayer_m = 0.001;
  static constexpr bool kAutoDisable = true;  ///< thresholds: ODE defaults
  static constexpr int kMaxContactsPerPair = 4;
};

// ---- Contact surfaces (§6.2) and their mixing (§6.3) -----------------------------

/// One object's contact surface as SimSpark's ContactJointHandler holds it: each
/// parameter has a mode flag; the pair value is the mean if both enable it, the
/// one value if one does, off if neither (§6.3). mu is always on.
struct SurfaceSpec {
  bool bounce = false;
  double bounce_value = 0;        ///< restitution
  double bounce_min_vel_mps = 0;  ///< ODE bounce_vel
  bool soft_erp = false;
  double soft_erp_value = 0;
  bool soft_cfm = false;
  double soft_cfm_value = 0;
  bool slip = false;                                    ///< force-dependent slip, both directions
  double slip_value = 0;                                ///< ODE slip1 = slip2
  double mu = std::numeric_limits<double>::infinity();  ///< Coulomb friction (dInfinity)
};

/// Every NAO collider, feet and toes included.
inline constexpr SurfaceSpec kNaoSurface{false, 0.001, 10.0, true, 0.6, true, 1e-4, true, 5e-3};
/// Ground plane: soft CFM value set but its mode never enabled (§6.2).
inline constexpr SurfaceSpec kGroundSurface{false, 0, 0, true, 0.2, false, 0.01, true, 5e-3};
inline constexpr SurfaceSpec kBallSurface{true, 0.8, 0.8, true, 0.5, true, 0.05, true, 0.6};
/// The default handler of colliders without their own (goal boxes, walls).
inline constexpr SurfaceSpec kDefaultSurface{true, 0.8, 2.0, false, 0, false, 0, false, 5e-3};

// ---- Drag (§5.5) ------------------------------------------------------------------

inline constexpr double kBallLinearDrag_Nspm = 0.01;
inline constexpr double kBallAngularDrag_Nmsprad = 0.00005;

// ---- Field (§8.1) -----------------------------------------------------------------

struct Field {
  static constexpr double kLength_m = 30.0;  ///< x
  static constexpr double kWidth_m = 20.0;   ///< y
  static constexpr double kHalfLength_m = kLength_m / 2;
  static constexpr double kHalfWidth_m = kWidth_m / 2;
  static constexpr double kCentreCircleRadius_m = 2.0;  ///< FreeKickDistance
  static constexpr int kCentreCircleChords = 10;        ///< vertices every 36° from +x
  static constexpr double kPenaltyDepth_m = 1.8;        ///< from the goal line
  static constexpr double kPenaltyHalfWidth_m = 3.0;
  static constexpr double kGoalHalfWidth_m = 1.05;
  static constexpr double kGoalDepth_m = 0.6;
  static constexpr double kGoalHeight_m = 0.8;
};

/// A static box geom (no body), world frame.
struct StaticBox {
  Vec3 centre_m;
  Vec3 size_m;
};

/// Left goal boxes (§8.2); the right goal is the left one mirrored in x.
inline constexpr std::array<StaticBox, 4> kLeftGoalBoxes{{
    {{-15.3, 1.07, 0.4}, {0.6, 0.04, 0.8}},   // side post/wall, +y
    {{-15.3, -1.07, 0.4}, {0.6, 0.04, 0.8}},  // side post/wall, -y
    {{-15.58, 0.0, 0.4}, {0.04, 2.1, 0.8}},   // back wall
    {{-15.3, 0.0, 0.82}, {0.6, 2.18, 0.04}},  // top plate
}};

/// Side walls (§8.1): 1 m thick, 1 m tall, centred at z = 0.
inline constexpr std::array<StaticBox, 4> kWalls{{
    {{24.99, 0, 0}, {1.0, 51.0, 1.0}},
    {{-24.99, 0, 0}, {1.0, 51.0, 1.0}},
    {{0, 25.0, 0}, {50.98, 1.0, 1.0}},
    {{0, -25.0, 0}, {50.98, 1.0, 1.0}},
}};

/// A named vision marker (protocol §5.8, static objects).
struct Landmark {
  std::string_view name;
  Vec3 p_world_m;
};

/// Static vision objects in the real server's scene order (protocol §5.8, "Ordering").
inline constexpr std::array<Landmark, 8> kLandmarks{{
    {"G1L", {-15, 1.05, 0.8}},
    {"G2L", {-15, -1.05, 0.8}},
    {"G2R", {15, -1.05, 0.8}},
    {"G1R", {15, 1.05, 0.8}},
    {"F1L", {-15, 10, 0}},
    {"F2L", {-15, -10, 0}},
    {"F1R", {15, 10, 0}},
    {"F2R", {15, -10, 0}},
}};

/// A straight field line on the ground (protocol §5.8, "Lines"), world frame, z = 0.
struct FieldLine {
  Vec3 a_m;
  Vec3 b_m;
};
inline constexpr int kFieldLineCount = 21;

/// The 21 field lines in the order the captures show them: centre line, goal
/// lines, side lines, the right then the left penalty area (front line, then the
/// two lines to the goal line), and the centre circle as 10 chords whose
/// vertices lie every 36 degrees from the +x axis.
inline std::array<FieldLine, kFieldLineCount> field_lines() {
  using F = Field;
  constexpr double L = F::kHalfLength_m;
  constexpr double W = F::kHalfWidth_m;
  constexpr double px = L - F::kPenaltyDepth_m;
  constexpr double py = F::kPenaltyHalfWidth_m;
  std::array<FieldLine, kFieldLineCount> lines{};
  int n = 0;
  auto add = [&](double x1, double y1, double x2, double y2) {
    lines[static_cast<std::size_t>(n++)] = {{x1, y1, 0}, {x2, y2, 0}};
  };
  add(0, -W, 0, W);
  add(L, -W, L, W);
  add(-L, -W, -L, W);
  add(L, W, -L, W);
  add(L, -W, -L, -W);
  for (double s : {1.0, -1.0}) {
    add(s * px, py, s * px, -py);
    add(s * px, py, s * L, py);
    add(s * px, -py, s * L, -py);
  }
  constexpr double r = F::kCentreCircleRadius_m;
  constexpr int chords = F::kCentreCircleChords;
  constexpr double kTwoPi = 6.283185307179586;
  for (int i = 0; i < chords; ++i) {
    const double a1 = kTwoPi * i / chords;
    const double a2 = kTwoPi * (i + 1) / chords;
    add(r * std::cos(a1), r * std::sin(a1), r * std::cos(a2), r * std::sin(a2));
  }
  return lines;
}

// ---- Ball (§8.3) ------------------------------------------------------------------

struct Ball {
  static constexpr double kRadius_m = 0.042;
  static constexpr double kMass_kg = 0.026;
  static constexpr Vec3 kStart_m{0, 0, 0.042};
};

// ---- Placement (§5.3, protocol §3, §6.2) -------------------------------------------

struct Placement {
  /// Torso centre of a new robot (model file position), torso frame parallel to world.
  static constexpr Vec3 kFileTorso_m{0, -1, 1.5};
  /// init/beam torso centre height (AgentRadius).
  static constexpr double kAgentRadius_m = 0.4;
  /// Default init place of the left team: x, first y, y step (protocol §3 step 4).
  static constexpr double kInitX_m = -14.2;
  static constexpr double kInitFirstY_m = 9.2;
  static constexpr double kInitStepY_m = 1.2;
  static constexpr double kInitWrapStepX_m = 0.8;
  /// Where a robot whose init failed is put.
  static constexpr Vec3 kInitFailed_m{0, 0, 10};
};

// ---- Vision (protocol §5.8) --------------------------------------------------------

struct VisionSpec {
  static constexpr double kHorizontalViewCone_deg = 120;
  static constexpr double kVerticalViewCone_deg = 120;
  static constexpr double kMinDistance_m = 0.1;
  static constexpr int kInterval_cycles = 3;
  static constexpr double kCalibrationError_m = 0.005;  ///< uniform ± per axis, per robot
  static constexpr double kDistanceSigma = 0.0965;      ///< d += N(0, σ)·d/100
  static constexpr double kThetaSigma_deg = 0.1480;
  static constexpr double kPhiSigma_deg = 0.1225;
};

}  // namespace rc3d::nao
