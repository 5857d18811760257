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
// CVODE state: pose and the true distance along the ground, as functions of the wheel odometry
// (the independent variable: m of travel for a drive, rad for a turn in place).
enum : int { kX, kY, kHeading, kDistance, kStateSize };

std::string fmt(const char* f, double a) {
  char b[64];
  std::snprintf(b, sizeof b, f, a);
  return b;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw MotionError(what);
}

// The wheels' first-order response to a commanded rate, in closed form from rate r0 at t = 0:
// the rate and the odometry rolled at time t, and the time at which they have rolled `travel`.
double lag_travel(double t, double r0, double rate_cmd, double tau) {
  return rate_cmd * t + (r0 - rate_cmd) * tau * -std::expm1(-t / tau);
}

double lag_rate(double t, double r0, double rate_cmd, double tau) {
  return rate_cmd + (r0 - rate_cmd) * std::exp(-t / tau);
}

double lag_time(double travel, double r0, double rate_cmd, double tau) {
  if (travel <= 0) return 0;
  if (r0 == rate_cmd) return travel / rate_cmd;
  // Travel is increasing in t, convex when the wheels speed up (r0 < rate_cmd) and concave when
  // they slow down. Newton then converges monotonically from the side the start lies on: the
  // asymptote t = (travel - (r0 - rate_cmd) tau) / rate_cmd lies beyond the root when speeding up,
  // travel / r0 before it when slowing down.
  double t = r0 < rate_cmd ? (travel - (r0 - rate_cmd) * tau) / rate_cmd : travel / r0;
  for (int i = 0; i < 100; ++i) {
    const double step =
        (lag_travel(t, r0, rate_cmd, tau) - travel) / lag_rate(t, r0, rate_cmd, tau);
    t -= step;
    if (std::fabs(step) <= 1e-15 * t) break;
  }
  return t;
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
  long steps = 0;

  // The maneuver being executed.
  Maneuver m;
  int index = -1;
  bool turning = false;
  double dir = 1;       // +1 forward / counter-clockwise, -1 reverse / clockwise
  double target = 0;    // odometry at the end [m or rad], > 0
  double odometry = 0;  // wheel odometry so far within the maneuver [m or rad]
  double cmd = 0;       // commanded wheel rate [m/s or rad/s]
  double rate0 = 0;     // wheel rate when the maneuver started [m/s or rad/s]
  double t_begin = 0;   // when it started [s]
  double spacing = 0;   // odometry between samples: output_dt_s at the commanded rate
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
  void store(N_Vector v, double odo);
  void begin(const Maneuver& man);
  void advance(double odo);
  void hold_slope(const TrajectorySample& s);
  bool record(const Observer& observe);
};

namespace {

// Derivatives by wheel odometry s, counted from the last sample (at odometry im.odometry): what
// the ground moves per unit the wheels roll does not depend on how fast they roll.
int rhs(sunrealtype s, N_Vector yv, N_Vector ydot, void* data) {
  const auto& im = *static_cast<const RoverMotion::Impl*>(data);
  const double* y = N_VGetArrayPointer(yv);
  double* d = N_VGetArrayPointer(ydot);
  const double moved = 1.0 - im.slip_at(im.odometry + s);  // what the ground sees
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
  // Adams with a dense Newton solve: in odometry the system has no fast mode (the wheel lag is
  // solved in closed form, see lag_time), and it is tiny.
  cvode = CVodeCreate(CV_ADAMS, ctx);
  require(cvode != nullptr, "CVodeCreate failed");
  check(CVodeSetErrHandlerFn(cvode, on_cvode_error, &cvode_message), "CVodeSetErrHandlerFn");
  check(CVodeInit(cvode, rhs, 0.0, y), "CVodeInit");
  check(CVodeSStolerances(cvode, p.rel_tol, p.abs_tol), "CVodeSStolerances");
  check(CVodeSetUserData(cvode, this), "CVodeSetUserData");
  check(CVodeSetLinearSolver(cvode, ls, jac), "CVodeSetLinearSolver");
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
  a[kDistance] = st.distance_m;
}

void RoverMotion::Impl::store(N_Vector v, double odo) {
  const double* a = N_VGetArrayPointer(v);
  if (turning) st.turned_rad += std::fabs(a[kHeading] - st.pose.heading_rad);
  st.pose = {a[kX], a[kY], a[kHeading]};
  st.distance_m = a[kDistance];
  odometry = odo;
  // The wheels' first-order response in closed form, from the maneuver's start: the time and
  // the rate at which they have rolled `odo`.
  const double tau = p.wheel_time_constant_s;
  const double t = lag_time(odo, rate0, cmd, tau);
  st.t_s = t_begin + t;
  st.wheel_rate = lag_rate(t, rate0, cmd, tau);
}

// The slope under the rover, from the last settled sample, holds until the next sample.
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
  spacing = p.output_dt_s * cmd;
  const int motion = (turning ? 2 : 1) * static_cast<int>(dir);
  if (motion != last_motion) st.wheel_rate = 0;  // stop before a change of kind or direction
  last_motion = motion;
  rate0 = st.wheel_rate;
  t_begin = st.t_s;
  const std::size_t nodes = static_cast<std::size_t>(target * unit_m / slip.correlation_m) + 3;
  lattice.resize(nodes);
  for (double& g : lattice) g = rng.normal();
}

// Integrates from the current sample (odometry `odometry`) to odometry `odo`: one
// initial-value problem in odometry counted from zero, since the held slope changes at samples.
void RoverMotion::Impl::advance(double odo) {
  const double span = odo - odometry;
  load(y);
  check(CVodeReInit(cvode, 0.0, y), "CVodeReInit");
  check(CVodeSetStopTime(cvode, span), "CVodeSetStopTime");
  sunrealtype reached = 0;
  check(CVode(cvode, span, y, &reached, CV_NORMAL), "CVode");
  long nst = 0;
  check(CVodeGetNumSteps(cvode, &nst), "CVodeGetNumSteps");
  steps += nst;
  store(y, odo);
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
  im.index = -1;
  im.last_motion = 0;
  im.samples.clear();
  return im.record(observe);
}

void RoverMotion::stop() {
  impl_->st.wheel_rate = 0;
  impl_->last_motion = 0;
}

void RoverMotion::rest_until(double t_s) {
  stop();
  impl_->st.t_s = std::max(impl_->st.t_s, t_s);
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
  // Samples every `spacing` of odometry from the maneuver's start, and at its end: the last
  // interval takes the rest (a sliver under a millionth of an interval joins the one before).
  const long intervals = std::max(1L, static_cast<long>(std::ceil(im.target / im.spacing - 1e-6)));
  for (long k = 1; k <= intervals; ++k) {
    im.advance(k == intervals ? im.target : static_cast<double>(k) * im.spacing);
    if (!im.record(observe)) return false;
  }
  return true;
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
