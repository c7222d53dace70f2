// ode_trace: an LD_PRELOAD library that writes, bit for bit, what a server hands
// ODE in every step: every body (mass, pose, velocities, accumulated force and
// torque, enabled flag), every joint (type, bodies, anchors, axes, parameters)
// and every contact joint made since the last step, before and after each
// dWorldStep / dWorldQuickStep. Both the stock rcssserver3d (through liboxygen)
// and simserver-lite call the same Debian libode through the PLT, so one trace
// format compares the two at the level where a last-digit percept difference
// starts. ode_trace_diff.py prints the first differing number.
//
//   ODE_TRACE=/tmp/stock.trace [ODE_TRACE_STEPS=200] [ODE_TRACE_MIN_BODIES=2] LD_PRELOAD=.../libode_trace.so server ...
//
// Numbers are written as C99 hex floats (%a), so a difference of one ulp shows.
// Steps are counted from the first one with ODE_TRACE_MIN_BODIES (default 2) bodies
// alive: a server steps the ball alone until an agent's robot is created.
// A development tool: nothing in the tests loads it.

#include <ode/ode.h>

#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <vector>

namespace {

struct Contact {
  dJointID joint;
  dContact contact;
};

struct Trace {
  std::FILE* out = nullptr;
  long max_steps = -1;
  std::size_t min_bodies = 2;  // a server steps the ball alone until a robot comes
  long step = 0;
  std::vector<dBodyID> bodies;    // creation order; nullptr once destroyed
  std::vector<dJointID> joints;   // non-contact joints, creation order
  std::vector<Contact> contacts;  // contact joints made since the last step
  std::vector<std::pair<const char*, int>> ops;  // body setters called since the last step
  std::vector<dSpaceID> spaces;                  // creation order
  std::mutex mutex;

  Trace() {
    const char* path = std::getenv("ODE_TRACE");
    if (path == nullptr) return;
    out = std::fopen(path, "w");
    if (out == nullptr) std::fprintf(stderr, "ode_trace: cannot open %s for writing\n", path);
    if (const char* n = std::getenv("ODE_TRACE_STEPS")) max_steps = std::strtol(n, nullptr, 10);
    if (const char* n = std::getenv("ODE_TRACE_MIN_BODIES"))
      min_bodies = static_cast<std::size_t>(std::strtoul(n, nullptr, 10));
  }
  std::size_t live_bodies() const {
    std::size_t n = 0;
    for (dBodyID b : bodies) n += b != nullptr ? 1 : 0;
    return n;
  }
  ~Trace() {
    if (out != nullptr) std::fclose(out);
  }
  bool on() const {
    return out != nullptr && (max_steps < 0 || step < max_steps) && live_bodies() >= min_bodies;
  }
};

Trace& trace() {
  static Trace t;
  return t;
}

template <typename F>
F next(const char* name) {
  void* f = dlsym(RTLD_NEXT, name);
  if (f == nullptr) {
    std::fprintf(stderr, "ode_trace: %s not found in the next library\n", name);
    std::abort();
  }
  return reinterpret_cast<F>(f);
}

int body_index(const Trace& t, dBodyID b) {
  if (b == nullptr) return -1;
  for (std::size_t i = 0; i < t.bodies.size(); ++i)
    if (t.bodies[i] == b) return static_cast<int>(i);
  return -2;
}

void put(std::FILE* f, const char* tag, const dReal* v, int n) {
  std::fprintf(f, " %s", tag);
  for (int i = 0; i < n; ++i) std::fprintf(f, " %a", v[i]);
}

void dump_body_state(Trace& t, const char* phase) {
  for (std::size_t i = 0; i < t.bodies.size(); ++i) {
    dBodyID b = t.bodies[i];
    if (b == nullptr) continue;
    std::fprintf(t.out, "%s %ld body %zu en %d", phase, t.step, i, dBodyIsEnabled(b));
    put(t.out, "p", dBodyGetPosition(b), 3);
    put(t.out, "q", dBodyGetQuaternion(b), 4);
    put(t.out, "R", dBodyGetRotation(b), 12);
    put(t.out, "v", dBodyGetLinearVel(b), 3);
    put(t.out, "w", dBodyGetAngularVel(b), 3);
    put(t.out, "F", dBodyGetForce(b), 3);
    put(t.out, "T", dBodyGetTorque(b), 3);
    std::fputc('\n', t.out);
  }
}

void dump_world(Trace& t, dWorldID w, dReal step_s) {
  dVector3 g;
  dWorldGetGravity(w, g);
  std::fprintf(t.out, "pre %ld world dt %a", t.step, step_s);
  put(t.out, "g", g, 3);
  std::fprintf(t.out, " cfm %a erp %a layer %a maxvel %a ad %d %a %a %d %d\n", dWorldGetCFM(w),
               dWorldGetERP(w), dWorldGetContactSurfaceLayer(w), dWorldGetContactMaxCorrectingVel(w),
               dWorldGetAutoDisableFlag(w), dWorldGetAutoDisableLinearThreshold(w),
               dWorldGetAutoDisableAngularThreshold(w), dWorldGetAutoDisableSteps(w),
               dWorldGetAutoDisableAverageSamplesCount(w));
  for (std::size_t i = 0; i < t.bodies.size(); ++i) {
    dBodyID b = t.bodies[i];
    if (b == nullptr) continue;
    dMass m;
    dBodyGetMass(b, &m);
    std::fprintf(t.out, "pre %ld mass %zu m %a", t.step, i, m.mass);
    put(t.out, "c", m.c, 3);
    put(t.out, "I", m.I, 12);
    std::fprintf(t.out, " ad %d %d grav %d\n", dBodyGetAutoDisableFlag(b),
                 dBodyGetAutoDisableSteps(b), dBodyGetGravityMode(b));
  }
  for (std::size_t i = 0; i < t.joints.size(); ++i) {
    dJointID j = t.joints[i];
    if (j == nullptr) continue;
    std::fprintf(t.out, "pre %ld joint %zu type %d b %d %d", t.step, i, dJointGetType(j),
                 body_index(t, dJointGetBody(j, 0)), body_index(t, dJointGetBody(j, 1)));
    if (dJointGetType(j) == dJointTypeHinge) {
      dVector3 a;
      dJointGetHingeAnchor(j, a);
      put(t.out, "a1", a, 3);
      dJointGetHingeAnchor2(j, a);
      put(t.out, "a2", a, 3);
      dJointGetHingeAxis(j, a);
      put(t.out, "axis", a, 3);
      const int params[] = {dParamLoStop, dParamHiStop, dParamVel, dParamFMax, dParamFudgeFactor,
                            dParamBounce, dParamCFM, dParamStopERP, dParamStopCFM};
      std::fprintf(t.out, " par");
      for (int p : params) std::fprintf(t.out, " %a", dJointGetHingeParam(j, p));
      std::fprintf(t.out, " angle %a", dJointGetHingeAngle(j));
    }
    std::fputc('\n', t.out);
  }
  for (std::size_t i = 0; i < t.contacts.size(); ++i) {
    const Contact& c = t.contacts[i];
    // A field whose mode bit is off is never read by ODE (SimSpark leaves stale
    // values there): written as 0 so that only what acts is compared.
    dSurfaceParameters s = c.contact.surface;
    if ((s.mode & dContactBounce) == 0) s.bounce = s.bounce_vel = 0;
    if ((s.mode & dContactSoftERP) == 0) s.soft_erp = 0;
    if ((s.mode & dContactSoftCFM) == 0) s.soft_cfm = 0;
    if ((s.mode & dContactSlip1) == 0) s.slip1 = 0;
    if ((s.mode & dContactSlip2) == 0) s.slip2 = 0;
    std::fprintf(t.out, "pre %ld contact %zu b %d %d mode %d mu %a bounce %a %a erp %a cfm %a slip %a %a",
                 t.step, i, body_index(t, dJointGetBody(c.joint, 0)),
                 body_index(t, dJointGetBody(c.joint, 1)), s.mode, s.mu, s.bounce, s.bounce_vel,
                 s.soft_erp, s.soft_cfm, s.slip1, s.slip2);
    put(t.out, "pos", c.contact.geom.pos, 3);
    put(t.out, "n", c.contact.geom.normal, 3);
    std::fprintf(t.out, " depth %a\n", c.contact.geom.depth);
  }
  // Each space's geoms in list order (the order its collide visits them): a body's
  // index, S<k> for a space, - for a static geom.
  for (std::size_t k = 0; k < t.spaces.size(); ++k) {
    dSpaceID sp = t.spaces[k];
    if (sp == nullptr) continue;
    std::fprintf(t.out, "pre %ld space %zu list", t.step, k);
    for (int i = 0; i < dSpaceGetNumGeoms(sp); ++i) {
      dGeomID g = dSpaceGetGeom(sp, i);
      if (dGeomIsSpace(g) != 0) {
        int n = -1;
        for (std::size_t m = 0; m < t.spaces.size(); ++m)
          if (reinterpret_cast<dGeomID>(t.spaces[m]) == g) n = static_cast<int>(m);
        std::fprintf(t.out, " S%d", n);
      } else if (dGeomGetBody(g) != nullptr) {
        std::fprintf(t.out, " %d", body_index(t, dGeomGetBody(g)));
      } else {
        std::fprintf(t.out, " -");
      }
    }
    std::fputc('\n', t.out);
  }
  for (std::size_t i = 0; i < t.ops.size(); ++i)
    std::fprintf(t.out, "pre %ld op %zu %s %d\n", t.step, i, t.ops[i].first, t.ops[i].second);
  dump_body_state(t, "pre");
}

template <typename StepFn>
int traced_step(const char* name, dWorldID w, dReal step_s) {
  static const auto real = next<StepFn>(name);
  Trace& t = trace();
  std::lock_guard<std::mutex> lock(t.mutex);
  if (!t.on()) {
    t.contacts.clear();
    t.ops.clear();
    return real(w, step_s);
  }
  dump_world(t, w, step_s);
  const int r = real(w, step_s);
  dump_body_state(t, "post");
  std::fflush(t.out);
  ++t.step;
  t.contacts.clear();  // the server empties its contact group before the next collide
  t.ops.clear();
  return r;
}

void record_op(const char* name, dBodyID b) {
  Trace& t = trace();
  std::lock_guard<std::mutex> lock(t.mutex);
  if (t.out != nullptr) t.ops.emplace_back(name, body_index(t, b));
}

void record_space(dSpaceID sp) {
  Trace& t = trace();
  std::lock_guard<std::mutex> lock(t.mutex);
  t.spaces.push_back(sp);
}

/// A destroyed object stays in its list as nullptr, so later indices keep their meaning.
template <typename Id>
void forget(std::vector<Id> Trace::*list, Id id) {
  Trace& t = trace();
  std::lock_guard<std::mutex> lock(t.mutex);
  for (auto& x : t.*list)
    if (x == id) x = nullptr;
}

}  // namespace

extern "C" {

dBodyID dBodyCreate(dWorldID w) {
  static const auto real = next<dBodyID (*)(dWorldID)>("dBodyCreate");
  dBodyID b = real(w);
  Trace& t = trace();
  std::lock_guard<std::mutex> lock(t.mutex);
  t.bodies.push_back(b);
  return b;
}

void dBodyDestroy(dBodyID b) {
  static const auto real = next<void (*)(dBodyID)>("dBodyDestroy");
  forget(&Trace::bodies, b);
  real(b);
}

#define RC3D_TRACE_JOINT(fn)                                                    \
  dJointID fn(dWorldID w, dJointGroupID g) {                                    \
    static const auto real = next<dJointID (*)(dWorldID, dJointGroupID)>(#fn); \
    dJointID j = real(w, g);                                                    \
    Trace& t = trace();                                                         \
    std::lock_guard<std::mutex> lock(t.mutex);                                  \
    t.joints.push_back(j);                                                      \
    return j;                                                                   \
  }
RC3D_TRACE_JOINT(dJointCreateHinge)
RC3D_TRACE_JOINT(dJointCreateUniversal)
RC3D_TRACE_JOINT(dJointCreateBall)
RC3D_TRACE_JOINT(dJointCreateFixed)
RC3D_TRACE_JOINT(dJointCreateSlider)
RC3D_TRACE_JOINT(dJointCreateHinge2)
#undef RC3D_TRACE_JOINT

dJointID dJointCreateContact(dWorldID w, dJointGroupID g, const dContact* c) {
  static const auto real =
      next<dJointID (*)(dWorldID, dJointGroupID, const dContact*)>("dJointCreateContact");
  dJointID j = real(w, g, c);
  Trace& t = trace();
  std::lock_guard<std::mutex> lock(t.mutex);
  t.contacts.push_back(Contact{j, *c});
  return j;
}

void dJointDestroy(dJointID j) {
  static const auto real = next<void (*)(dJointID)>("dJointDestroy");
  forget(&Trace::joints, j);
  real(j);
}

void dJointGroupEmpty(dJointGroupID g) {
  static const auto real = next<void (*)(dJointGroupID)>("dJointGroupEmpty");
  {
    Trace& t = trace();
    std::lock_guard<std::mutex> lock(t.mutex);
    t.contacts.clear();
  }
  real(g);
}

int dWorldStep(dWorldID w, dReal step_s) {
  return traced_step<int (*)(dWorldID, dReal)>("dWorldStep", w, step_s);
}

int dWorldQuickStep(dWorldID w, dReal step_s) {
  return traced_step<int (*)(dWorldID, dReal)>("dWorldQuickStep", w, step_s);
}

// Body setters: their order decides the order of the geoms in a space (ODE moves a
// clean geom to the front of its space's list when its body is moved), and so
// the order of the contacts.
void dBodySetPosition(dBodyID b, dReal x, dReal y, dReal z) {
  static const auto real = next<void (*)(dBodyID, dReal, dReal, dReal)>("dBodySetPosition");
  record_op("setpos", b);
  real(b, x, y, z);
}
void dBodySetRotation(dBodyID b, const dMatrix3 R) {
  static const auto real = next<void (*)(dBodyID, const dMatrix3)>("dBodySetRotation");
  record_op("setrot", b);
  real(b, R);
}
void dBodySetQuaternion(dBodyID b, const dQuaternion q) {
  static const auto real = next<void (*)(dBodyID, const dQuaternion)>("dBodySetQuaternion");
  record_op("setquat", b);
  real(b, q);
}
void dBodyEnable(dBodyID b) {
  static const auto real = next<void (*)(dBodyID)>("dBodyEnable");
  record_op("enable", b);
  real(b);
}
void dBodyDisable(dBodyID b) {
  static const auto real = next<void (*)(dBodyID)>("dBodyDisable");
  record_op("disable", b);
  real(b);
}

dSpaceID dSimpleSpaceCreate(dSpaceID parent) {
  static const auto real = next<dSpaceID (*)(dSpaceID)>("dSimpleSpaceCreate");
  dSpaceID sp = real(parent);
  record_space(sp);
  return sp;
}
dSpaceID dHashSpaceCreate(dSpaceID parent) {
  static const auto real = next<dSpaceID (*)(dSpaceID)>("dHashSpaceCreate");
  dSpaceID sp = real(parent);
  record_space(sp);
  return sp;
}
void dSpaceDestroy(dSpaceID sp) {
  static const auto real = next<void (*)(dSpaceID)>("dSpaceDestroy");
  forget(&Trace::spaces, sp);
  real(sp);
}

}  // extern "C"
