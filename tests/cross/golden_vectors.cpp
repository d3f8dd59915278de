// Determinism golden vectors (the proof of DESIGN.md §5): a fixed input set pushed through every
// core/math function, Eigen fixed-size 3x3 / quaternion algebra and the model step, with every
// output's bits folded into digests. Built for x86-64, Cortex-A7 and Cortex-M4F; the cross ctest
// fails unless the three print the same digests.
//
// Build-time variants (negative controls, see tests/cross/CMakeLists.txt):
//   RVP_GOLDEN_USE_LIBM   the math group calls the C library (glibc / newlib) instead of core/math.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "core/math/basic.hpp"
#include "core/math/exp_log.hpp"
#include "core/math/inverse_trig.hpp"
#include "core/math/trig.hpp"
#include "core/model/quad_model.hpp"
#include "core/model/rover_model.hpp"

#ifdef RVP_GOLDEN_USE_LIBM
#include <cmath>
#endif

namespace {

// FNV-1a over the 32 output bits. NaNs are folded to one pattern (their sign bit differs between
// x86 and ARM; DESIGN.md §5) and counted separately so a NaN cannot hide.
class Digest {
 public:
  void add(float f) {
    uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    if ((u & 0x7F800000u) == 0x7F800000u && (u & 0x007FFFFFu) != 0u) {
      u = 0x7FC00000u;
      ++nans_;
    }
    add_bits(u, 4);
    ++count_;
  }
  void add_u64(uint64_t v) { add_bits(v, 8); }
  uint64_t value() const { return h_; }
  uint32_t count() const { return count_; }
  uint32_t nans() const { return nans_; }

 private:
  void add_bits(uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) {
      h_ ^= (v >> (8 * i)) & 0xFFu;
      h_ *= 0x100000001B3ull;
    }
  }

  uint64_t h_ = 0xCBF29CE484222325ull;
  uint32_t count_ = 0;
  uint32_t nans_ = 0;
};

// xorshift32: the same sequence on every target (no <random>, whose distributions are
// implementation-defined).
class Rng {
 public:
  explicit Rng(uint32_t seed) : s_(seed) {}
  uint32_t next() {
    s_ ^= s_ << 13;
    s_ ^= s_ >> 17;
    s_ ^= s_ << 5;
    return s_;
  }
  // Uniform in [lo, hi): 24 random mantissa bits, exact float arithmetic on every target.
  float uniform(float lo, float hi) {
    const float unit = static_cast<float>(next() >> 8) * (1.0f / 16777216.0f);
    return lo + (hi - lo) * unit;
  }

 private:
  uint32_t s_;
};

// Draws are sequenced through locals: the evaluation order of function arguments is unspecified
// (GCC evaluates them in different orders on x86-64 and ARM), so never draw inside an argument list.
Eigen::Vector3f random_vec3(Rng& rng, float lo, float hi) {
  const float x = rng.uniform(lo, hi);
  const float y = rng.uniform(lo, hi);
  const float z = rng.uniform(lo, hi);
  return Eigen::Vector3f(x, y, z);
}

Eigen::Quaternionf random_unit_quaternion(Rng& rng) {
  const float w = rng.uniform(-1.0f, 1.0f);
  const Eigen::Vector3f xyz = random_vec3(rng, -1.0f, 1.0f);
  Eigen::Quaternionf q(w, xyz.x(), xyz.y(), xyz.z());
  q.normalize();
  return q;
}

struct MathFns {
  float (*fn1)(float);
  float lo, hi;
  const char* name;
};

#ifdef RVP_GOLDEN_USE_LIBM
float f_sin(float x) { return std::sin(x); }
float f_cos(float x) { return std::cos(x); }
float f_tan(float x) { return std::tan(x); }
float f_atan(float x) { return std::atan(x); }
float f_asin(float x) { return std::asin(x); }
float f_acos(float x) { return std::acos(x); }
float f_exp(float x) { return std::exp(x); }
float f_log(float x) { return std::log(x); }
float f_atan2(float y, float x) { return std::atan2(y, x); }
#else
float f_sin(float x) { return rvp::math::sin(x); }
float f_cos(float x) { return rvp::math::cos(x); }
float f_tan(float x) { return rvp::math::tan(x); }
float f_atan(float x) { return rvp::math::atan(x); }
float f_asin(float x) { return rvp::math::asin(x); }
float f_acos(float x) { return rvp::math::acos(x); }
float f_exp(float x) { return rvp::math::exp(x); }
float f_log(float x) { return rvp::math::log(x); }
float f_atan2(float y, float x) { return rvp::math::atan2(y, x); }
#endif
float f_sqrt(float x) { return rvp::math::sqrt(x); }

constexpr int kPerFunction = 12000;

void math_group(Digest& d) {
  const MathFns fns[] = {
      {f_sin, -100.0f, 100.0f, "sin"},  {f_cos, -100.0f, 100.0f, "cos"},
      {f_tan, -1.5f, 1.5f, "tan"},      {f_atan, -50.0f, 50.0f, "atan"},
      {f_asin, -1.0f, 1.0f, "asin"},    {f_acos, -1.0f, 1.0f, "acos"},
      {f_exp, -20.0f, 20.0f, "exp"},    {f_log, 1e-6f, 1e6f, "log"},
      {f_sqrt, 0.0f, 1e4f, "sqrt"},
  };
  Rng rng(0x1234567u);
  for (const MathFns& f : fns) {
    for (int i = 0; i < kPerFunction; ++i) d.add(f.fn1(rng.uniform(f.lo, f.hi)));
  }
  for (int i = 0; i < kPerFunction; ++i) {
    const float y = rng.uniform(-10.0f, 10.0f), x = rng.uniform(-10.0f, 10.0f);
    d.add(f_atan2(y, x));
  }
}

void eigen_group(Digest& d) {
  Rng rng(0xBADC0DEu);
  for (int i = 0; i < 6000; ++i) {
    Eigen::Matrix3f a, b;
    for (int k = 0; k < 9; ++k) {
      a.data()[k] = rng.uniform(-2.0f, 2.0f);
      b.data()[k] = rng.uniform(-2.0f, 2.0f);
    }
    a += 3.0f * Eigen::Matrix3f::Identity();  // keep it well conditioned for the inverse
    const Eigen::Matrix3f c = a * b;
    const Eigen::Matrix3f inv = a.inverse();
    const Eigen::Vector3f v = random_vec3(rng, -5.0f, 5.0f);
    const Eigen::Vector3f w = c * v;
    const Eigen::Vector3f x = v.cross(w);
    for (int k = 0; k < 9; ++k) d.add(c.data()[k]);
    for (int k = 0; k < 9; ++k) d.add(inv.data()[k]);
    for (int k = 0; k < 3; ++k) d.add(x[k]);
    d.add(w.norm());

    const Eigen::Quaternionf q = random_unit_quaternion(rng);
    const Eigen::Quaternionf r = random_unit_quaternion(rng);
    const Eigen::Quaternionf qr = q * r;
    const Eigen::Matrix3f rot = qr.toRotationMatrix();
    const Eigen::Vector3f rv = qr * v;
    for (int k = 0; k < 4; ++k) d.add(qr.coeffs()[k]);
    for (int k = 0; k < 9; ++k) d.add(rot.data()[k]);
    for (int k = 0; k < 3; ++k) d.add(rv[k]);
  }
}

// A rigid-body attitude/position propagation mixing the math functions with Eigen the way the
// models do: yaw from the rotation matrix, trig of Euler angles, exponential motor lag, drag.
void rigid_body_group(Digest& d) {
  Eigen::Vector3f pos = Eigen::Vector3f::Zero(), vel(1.0f, -0.5f, 0.2f), rate(0.3f, -0.2f, 0.1f);
  Eigen::Quaternionf q = Eigen::Quaternionf::Identity();
  const float dt = 0.0025f;
  float thrust = 14.0f;
  const float lag = 1.0f - f_exp(-dt / 0.03f);
  Rng rng(0xFEEDu);
  for (int i = 0; i < 8000; ++i) {
    const float cmd = 14.0f + 3.0f * f_sin(0.01f * static_cast<float>(i));
    thrust += lag * (cmd - thrust);
    const Eigen::Matrix3f rot = q.toRotationMatrix();
    const float yaw = f_atan2(rot(1, 0), rot(0, 0));
    const float roll = f_atan2(rot(2, 1), rot(2, 2));
    const float pitch = f_asin(rvp::math::constrain(-rot(2, 0), -1.0f, 1.0f));
    const Eigen::Vector3f drag = -0.1f * f_sqrt(vel.squaredNorm()) * vel;
    const Eigen::Vector3f acc = rot * Eigen::Vector3f(0.0f, 0.0f, -thrust / 1.5f) +
                                Eigen::Vector3f(0.0f, 0.0f, 9.80665f) + drag;
    pos += dt * vel;
    vel += dt * acc;
    const float torque_x = rng.uniform(-1.0f, 1.0f);
    const float torque_y = rng.uniform(-1.0f, 1.0f);
    rate += dt * Eigen::Vector3f(torque_x, torque_y, f_cos(yaw));
    const Eigen::Quaternionf dq(1.0f, 0.5f * dt * rate.x(), 0.5f * dt * rate.y(), 0.5f * dt * rate.z());
    q = (q * dq).normalized();
    d.add(pos.x());
    d.add(pos.y());
    d.add(pos.z());
    d.add(roll);
    d.add(pitch);
    d.add(yaw);
    d.add(f_log(1.0f + thrust));
  }
}

void add_state(Digest& d, const rvp::core::VehicleState& s) {
  for (float v : s.pos_ned_m) d.add(v);
  for (float v : s.vel_ned_mps) d.add(v);
  for (float v : s.euler_rad) d.add(v);
  for (float v : s.rates_body_radps) d.add(v);
}

// The on-board models themselves (core/model): closed under pseudo-random motor commands.
void model_group(Digest& d) {
  using namespace rvp::core;
  model::QuadCoefficients qc;
  qc.thrust_mps2 = 6.1f;
  qc.drag_xy_per_s = 0.21f;
  qc.drag_z_per_s = 0.37f;
  qc.roll_accel_radps2 = 118.0f;
  qc.pitch_accel_radps2 = 109.0f;
  qc.yaw_accel_radps2 = 7.5f;
  qc.rate_damping_rp_per_s = 2.2f;
  qc.rate_damping_y_per_s = 0.9f;
  VehicleState s{};
  s.pos_ned_m[2] = -10.0f;
  Rng rng(0xC0FFEEu);
  for (int i = 0; i < 6000; ++i) {
    const float base = 0.64f + rng.uniform(-0.02f, 0.02f);
    const ActuatorCommand u{{base + rng.uniform(-0.01f, 0.01f), base + rng.uniform(-0.01f, 0.01f),
                             base + rng.uniform(-0.01f, 0.01f), base + rng.uniform(-0.01f, 0.01f)}};
    add_state(d, model::quad_derivative(qc, s, u));
    s = model::quad_step(qc, s, u, 0.0025f);
    add_state(d, s);
  }
  model::RoverCoefficients rc;
  rc.throttle_accel_mps2 = 3.1f;
  rc.drag_per_s = 1.4f;
  rc.lateral_damping_per_s = 7.0f;
  rc.steer_yaw_accel_radps2 = 1.9f;
  rc.yaw_damping_mps2 = 3.8f;
  rc.understeer_damping_per_m = 0.2f;
  rc.damping_fade_m3ps2 = 1.1f;  // its κ² hold acts above κ ≈ 1.07
  VehicleState r{};
  for (int i = 0; i < 3000; ++i) {
    const ActuatorCommand u{{rng.uniform(-0.2f, 0.8f), rng.uniform(-1.0f, 1.0f), 0.0f, 0.0f}};
    r = model::rover_step(rc, r, u, 0.02f);
    add_state(d, r);
  }
  // Yaw rates beyond the trajectory's: the fade's κ² hold (|κ| up to 4 /m at the soft speed floor).
  for (int i = 0; i <= 200; ++i) {
    VehicleState q = r;
    q.rates_body_radps[2] = 0.02f * static_cast<float>(i - 100);
    add_state(d, model::rover_derivative(rc, q, ActuatorCommand{{0.3f, rng.uniform(-1.0f, 1.0f), 0.0f, 0.0f}}));
  }
}

// newlib-nano's printf has no %ll: print 64-bit values as two 32-bit halves everywhere.
unsigned long hi32(uint64_t v) { return static_cast<unsigned long>(v >> 32); }
unsigned long lo32(uint64_t v) { return static_cast<unsigned long>(v & 0xFFFFFFFFu); }

void print(const char* group, const Digest& d) {
  std::printf("digest %-10s %08lx%08lx n=%lu nan=%lu\n", group, hi32(d.value()), lo32(d.value()),
              static_cast<unsigned long>(d.count()), static_cast<unsigned long>(d.nans()));
}

}  // namespace

int main() {
  Digest math, eigen, body, model, all;
  math_group(math);
  eigen_group(eigen);
  rigid_body_group(body);
  model_group(model);
  print("math", math);
  print("eigen", eigen);
  print("rigidbody", body);
  print("model", model);
  all.add_u64(math.value());
  all.add_u64(eigen.value());
  all.add_u64(body.value());
  all.add_u64(model.value());
  const unsigned long total =
      static_cast<unsigned long>(math.count() + eigen.count() + body.count() + model.count());
  std::printf("digest %-10s %08lx%08lx evaluations=%lu\n", "all", hi32(all.value()), lo32(all.value()), total);
  return 0;
}
