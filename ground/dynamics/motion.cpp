#include "ground/dynamics/motion.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "ground/dynamics/gaussian.hpp"

namespace rp::ground {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
// CVODE state: pose, the wheels' commanded-rate response, odometry within the maneuver (m or rad)
// and the true distance along the ground.
enum : int { kX, kY, kHeading, kRate, kOdometry, kDistance, kStateSize };

std::string fmt(const char* f, double a) {
  char b[64];
  std::snprintf(b, sizeof b, f, a);
  return b;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw MotionError(what);
}

}  // namespace

std::string Maneuver::describe() const {
  if (kind == Kind::kTurn) return "turn " + fmt("%g", turn_rad / kDeg) + " deg";
  if (curvature_1pm == 0) return "straight " + fmt("%g", length_m) + " m";
  return "arc " + fmt("%g", curvature_1pm) + " 1/m for " + fmt("%g", length_m) + " m";
}

SettleFn settle_on(RoverSettler& settler, const HeightGrid& terrain) {
  return [&settler, &terrain](const Pose2& p) { return settler.settle(terrain, p); };
}

void MotionParams::validate() const {
  auto pos = [](double v, const char* name) {
    require(std::isfinite(v) && v > 0, std::string("motion parameter ") + name + " = " +
                                           fmt("%g", v) + " must be positive and finite");
  };
  pos(wheel_speed_max_mps, "wheel_speed_max_mps");
  pos(turn_rate_max_dps, "turn_rate_max_dps");
  pos(wheel_time_constant_s, "wheel_time_constant_s");
  pos(output_dt_s, "output_dt_s");
  pos(rel_tol, "rel_tol");
  pos(abs_tol, "abs_tol");
}

void SlipParams::validate() const {
  const double v[] = {uphill_per_deg, downhill_per_deg, turn_per_deg, sigma, sigma_per_deg};
  const char* n[] = {"uphill_per_deg", "downhill_per_deg", "turn_per_deg", "sigma",
                     "sigma_per_deg"};
  for (int i = 0; i < 5; ++i)
    require(std::isfinite(v[i]) && v[i] >= 0,
            std::string("slip parameter ") + n[i] + " = " + fmt("%g", v[i]) + " must be >= 0");
  require(std::isfinite(correlation_m) && correlation_m > 0,
          "slip parameter correlation_m must be positive");
  require(min_slip <= 0 && max_slip >= 0 && max_slip < 1,
          "slip parameters need min_slip <= 0 <= max_slip < 1");
}

double SlipParams::mean(double inclination_deg) const {
  const double s =
      inclination_deg >= 0 ? uphill_per_deg * inclination_deg : downhill_per_deg * inclination_deg;
  return std::min(std::max(s, min_slip), max_slip);
}

double SlipParams::sigma_at(double inclination_deg) const {
  return sigma + sigma_per_deg * std::fabs(inclination_deg);
}

double fastest_wheel_factor(const RoverGeometry& g, double k) {
  // Wheel i at (x, y) moves about the turn centre (0, 1/k): speed = v * |(k x, 1 - k y)|.
  double f = 0;
  for (int w = 0; w < kWheels; ++w) {
    const Vec3 a = g.axle_nominal_m(w);
    f = std::max(f, std::hypot(k * a.x, 1.0 - k * a.y));
  }
  return f;
}

double turn_radius_m(const RoverGeometry& g) {
  double r = 0;
  for (int w = 0; w < kWheels; ++w) {
    const Vec3 a = g.axle_nominal_m(w);
    r = std::max(r, std::hypot(a.x, a.y));
  }
  return r;
}

struct RoverMotion::Impl {
  SettleFn settle;
  MotionParams p;
  SlipParams slip;
  GaussianRng rng;

  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  SUNMatrix jac = nullptr;
  SUNLinearSolver ls = nullptr;
  void* cvode = nullptr;
  std::string cvode_message;  // the last message CVODE reported, for errors

  MotionState st;
  std::vector<TrajectorySample> samples;
  double t_origin = 0;  // output grid: t_origin + k * output_dt_s
  long next_k = 1;
  long steps = 0;

  // The maneuver being executed.
  Maneuver m;
  int index = -1;
  bool turning = false;
  double dir = 1;       // +1 forward / counter-clockwise, -1 reverse / clockwise
  double target = 0;    // odometry at the end [m or rad], > 0
  double odometry = 0;  // wheel odometry so far within the maneuver [m or rad]
  double cmd = 0;       // commanded wheel rate [m/s or rad/s]
  double unit_m = 1;    // wheel travel per odometry unit, for the slip noise [m]
  int last_motion = 0;  // signature of the last maneuver's kind and direction (0 = at rest)
  std::vector<double> lattice;
  // Held over one output interval: slip statistics and horizontal projection.
  double slip_mean = 0, slip_sigma = 0, cos_pitch = 1;
  double inclination_deg = 0, tilt_deg = 0;

  Impl(SettleFn s, const MotionParams& mp, const SlipParams& sp, std::uint64_t seed)
      : settle(std::move(s)), p(mp), slip(sp), rng(seed) {}
  ~Impl();
  void create();
  void check(int flag, const char* call) const;
  double noise(double odo) const;
  double slip_at(double odo) const;
  void load(N_Vector v) const;
  void store(N_Vector v);
  void begin(const Maneuver& man);
  void reinit();
  void hold_slope(const TrajectorySample& s);
  bool record(const Observer& observe);
  double next_output() const { return t_origin + next_k * p.output_dt_s; }
};

namespace {

int rhs(sunrealtype, N_Vector yv, N_Vector ydot, void* data) {
  const auto& im = *static_cast<const RoverMotion::Impl*>(data);
  const double* y = N_VGetArrayPointer(yv);
  double* d = N_VGetArrayPointer(ydot);
  const double rate = y[kRate];
  const double moved = (1.0 - im.slip_at(y[kOdometry])) * rate;  // what the ground sees
  d[kRate] = (im.cmd - rate) / im.p.wheel_time_constant_s;
  d[kOdometry] = rate;
  if (im.turning) {
    d[kX] = d[kY] = d[kDistance] = 0;
    d[kHeading] = im.dir * moved;
  } else {
    // Odometry counts travel along the ground; the map sees its horizontal projection.
    const double h = y[kHeading], v = im.dir * moved * im.cos_pitch;
    d[kX] = v * std::cos(h);
    d[kY] = v * std::sin(h);
    d[kHeading] = im.dir * moved * im.m.curvature_1pm;
    d[kDistance] = moved;
  }
  return 0;
}

int end_of_maneuver(sunrealtype, N_Vector yv, sunrealtype* g, void* data) {
  const auto& im = *static_cast<const RoverMotion::Impl*>(data);
  g[0] = N_VGetArrayPointer(yv)[kOdometry] - im.target;
  return 0;
}

void on_cvode_error(int, const char*, const char* function, char* msg, void* data) {
  *static_cast<std::string*>(data) = std::string(function) + ": " + msg;
}

}  // namespace

RoverMotion::Impl::~Impl() {
  if (cvode) CVodeFree(&cvode);
  if (ls) SUNLinSolFree(ls);
  if (jac) SUNMatDestroy(jac);
  if (y) N_VDestroy(y);
  if (ctx) SUNContext_Free(&ctx);
}

void RoverMotion::Impl::check(int flag, const char* call) const {
  if (flag >= 0) return;
  char* name = CVodeGetReturnFlagName(flag);  // malloc'd by SUNDIALS
  const std::string flag_name = name ? name : "unknown flag";
  std::free(name);
  const std::string where =
      index >= 0 ? "maneuver " + std::to_string(index) + " (" + m.describe() + ")" : "setup";
  throw MotionError(std::string(call) + " failed at t=" + fmt("%.6g", st.t_s) + " s during " +
                    where + ": " + flag_name +
                    (cvode_message.empty() ? "" : " (" + cvode_message + ")"));
}

void RoverMotion::Impl::create() {
  if (SUNContext_Create(nullptr, &ctx) != 0) throw MotionError("SUNContext_Create failed");
  y = N_VNew_Serial(kStateSize, ctx);
  require(y != nullptr, "N_VNew_Serial failed");
  N_VConst(0.0, y);
  jac = SUNDenseMatrix(kStateSize, kStateSize, ctx);
  require(jac != nullptr, "SUNDenseMatrix failed");
  ls = SUNLinSol_Dense(y, jac, ctx);
  require(ls != nullptr, "SUNLinSol_Dense failed");
  // BDF with a dense Newton solve: the wheel lag is the only fast mode, and the system is tiny.
  cvode = CVodeCreate(CV_BDF, ctx);
  require(cvode != nullptr, "CVodeCreate failed");
  check(CVodeSetErrHandlerFn(cvode, on_cvode_error, &cvode_message), "CVodeSetErrHandlerFn");
  check(CVodeInit(cvode, rhs, 0.0, y), "CVodeInit");
  check(CVodeSStolerances(cvode, p.rel_tol, p.abs_tol), "CVodeSStolerances");
  check(CVodeSetUserData(cvode, this), "CVodeSetUserData");
  check(CVodeSetLinearSolver(cvode, ls, jac), "CVodeSetLinearSolver");
  check(CVodeRootInit(cvode, 1, end_of_maneuver), "CVodeRootInit");
  check(CVodeSetMaxStep(cvode, p.output_dt_s), "CVodeSetMaxStep");
  check(CVodeSetMaxNumSteps(cvode, 100000), "CVodeSetMaxNumSteps");
}

double RoverMotion::Impl::noise(double odo) const {
  // Gaussian values on a lattice in wheel travel, joined by a C1 smoothstep so CVODE sees a smooth
  // right-hand side; its mean is zero everywhere, so expected progress is (1 - mean slip).
  const double u = std::max(odo * unit_m, 0.0) / slip.correlation_m;
  const std::size_t last = lattice.size() - 2;
  std::size_t k = static_cast<std::size_t>(u);
  double f = u - static_cast<double>(k);
  if (k > last) k = last, f = 1.0;
  const double s = f * f * (3.0 - 2.0 * f);
  return lattice[k] + (lattice[k + 1] - lattice[k]) * s;
}

double RoverMotion::Impl::slip_at(double odo) const {
  const double s = slip_mean + slip_sigma * noise(odo);
  return std::min(std::max(s, slip.min_slip), slip.max_slip);
}

void RoverMotion::Impl::load(N_Vector v) const {
  double* a = N_VGetArrayPointer(v);
  a[kX] = st.pose.x_m, a[kY] = st.pose.y_m, a[kHeading] = st.pose.heading_rad;
  a[kRate] = st.wheel_rate, a[kOdometry] = odometry, a[kDistance] = st.distance_m;
}

void RoverMotion::Impl::store(N_Vector v) {
  const double* a = N_VGetArrayPointer(v);
  if (turning) st.turned_rad += std::fabs(a[kHeading] - st.pose.heading_rad);
  st.pose = {a[kX], a[kY], a[kHeading]};
  st.wheel_rate = a[kRate];
  odometry = a[kOdometry];
  st.distance_m = a[kDistance];
}

// The slope under the rover, from the last settled sample, holds until the next output step.
void RoverMotion::Impl::hold_slope(const TrajectorySample& s) {
  if (s.settled) {
    tilt_deg = s.state.tilt_rad / kDeg;
    inclination_deg = -s.state.pitch_rad / kDeg;  // pitch > 0 is nose down
    cos_pitch = std::cos(s.state.pitch_rad);
  }
  const double incl = turning ? tilt_deg : dir * inclination_deg;
  slip_mean = turning ? std::min(slip.turn_per_deg * incl, slip.max_slip) : slip.mean(incl);
  slip_sigma = slip.sigma_at(incl);
}

void RoverMotion::Impl::begin(const Maneuver& man) {
  m = man;
  ++index;
  turning = man.kind == Maneuver::Kind::kTurn;
  const double amount = turning ? man.turn_rad : man.length_m;
  dir = amount < 0 ? -1.0 : 1.0;
  target = std::fabs(amount);
  odometry = 0;
  if (turning) {
    const double r = turn_radius_m(p.geometry);
    cmd = std::min(p.turn_rate_max_dps * kDeg, p.wheel_speed_max_mps / r);
    unit_m = r;
  } else {
    cmd = p.wheel_speed_max_mps / fastest_wheel_factor(p.geometry, man.curvature_1pm);
    unit_m = 1.0;
  }
  const int motion = (turning ? 2 : 1) * static_cast<int>(dir);
  if (motion != last_motion) st.wheel_rate = 0;  // stop before a change of kind or direction
  last_motion = motion;
  const std::size_t nodes = static_cast<std::size_t>(target * unit_m / slip.correlation_m) + 3;
  lattice.resize(nodes);
  for (double& g : lattice) g = rng.normal();
}

void RoverMotion::Impl::reinit() {
  load(y);
  check(CVodeReInit(cvode, st.t_s, y), "CVodeReInit");
  check(CVodeSetStopTime(cvode, next_output()), "CVodeSetStopTime");
}

bool RoverMotion::Impl::record(const Observer& observe) {
  TrajectorySample s;
  s.t_s = st.t_s;
  s.maneuver = index;
  s.pose = st.pose;
  s.distance_m = st.distance_m;
  s.turned_deg = st.turned_rad / kDeg;
  try {
    s.state = settle(st.pose);
    s.settled = true;
  } catch (const SettleError& e) {
    s.settle_error = e.what();
  }
  s.slip = index >= 0 && st.wheel_rate > 0 ? slip_at(odometry) : 0.0;
  const double moved = (1.0 - s.slip) * st.wheel_rate;
  s.speed_mps = turning ? 0.0 : moved * cos_pitch;
  s.yaw_rate_dps = (turning ? dir * moved : dir * moved * m.curvature_1pm) / kDeg;
  samples.push_back(s);
  hold_slope(samples.back());
  return !observe || observe(samples.back());
}

RoverMotion::RoverMotion(SettleFn settle, const MotionParams& params, const SlipParams& slip,
                         std::uint64_t seed)
    : impl_(std::make_unique<Impl>(std::move(settle), params, slip, seed)) {
  require(static_cast<bool>(impl_->settle), "RoverMotion needs a settle function");
  params.validate();
  slip.validate();
  impl_->create();
}

RoverMotion::~RoverMotion() = default;

bool RoverMotion::reset(const Pose2& start, double t0_s, const Observer& observe) {
  Impl& im = *impl_;
  im.st = MotionState{};
  im.st.t_s = t0_s;
  im.st.pose = start;
  im.t_origin = t0_s;
  im.next_k = 1;
  im.index = -1;
  im.last_motion = 0;
  im.samples.clear();
  return im.record(observe);
}

void RoverMotion::stop() {
  impl_->st.wheel_rate = 0;
  impl_->last_motion = 0;
}

bool RoverMotion::execute(const Maneuver& man, const Observer& observe) {
  Impl& im = *impl_;
  const bool turn = man.kind == Maneuver::Kind::kTurn;
  const double amount = turn ? man.turn_rad : man.length_m;
  require(std::isfinite(amount) && std::isfinite(man.curvature_1pm),
          "maneuver " + man.describe() + ": not finite");
  require(!turn || std::fabs(amount) <= 2 * kPi + 1e-9,
          "maneuver " + man.describe() + ": a turn in place is at most 360 deg");
  require(turn || std::fabs(man.curvature_1pm) <= 10.0,
          "maneuver " + man.describe() + ": |curvature| must be <= 10 1/m");
  require(turn || std::fabs(amount) <= 1e4,
          "maneuver " + man.describe() + ": |length| must be <= 10 km");
  require(!im.samples.empty(), "RoverMotion::execute before reset()");
  if (amount == 0) return true;
  im.begin(man);
  im.hold_slope(im.samples.back());
  im.reinit();
  for (;;) {
    const double tout = im.next_output();
    sunrealtype t = im.st.t_s;
    const int flag = CVode(im.cvode, tout, im.y, &t, CV_NORMAL);
    im.check(flag, "CVode");
    long nst = 0;
    im.check(CVodeGetNumSteps(im.cvode, &nst), "CVodeGetNumSteps");
    im.steps += nst;
    im.st.t_s = t;
    im.store(im.y);
    // A root exactly at an output time may come back as the stop time: then the odometry has
    // arrived, and a restart there would never see the root again.
    const bool done = flag == CV_ROOT_RETURN || im.odometry >= im.target;
    if (!done || t >= tout - 1e-9 * im.p.output_dt_s) ++im.next_k;
    if (!im.record(observe)) return false;
    if (done) return true;
    im.reinit();
  }
}

const MotionState& RoverMotion::state() const {
  return impl_->st;
}
const std::vector<TrajectorySample>& RoverMotion::samples() const {
  return impl_->samples;
}
const MotionParams& RoverMotion::params() const {
  return impl_->p;
}
long RoverMotion::cvode_steps() const {
  return impl_->steps;
}

}  // namespace rp::ground
