// The adapter a robot framework wraps (include/robosmc/deploy/torque_adapter.hpp): the same bits
// as the controller called directly, through each of its array forms; the limits clip; a
// non-finite or wrongly sized input holds the last command; no allocation in a cycle.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "robosmc/control/pd.hpp"
#include "robosmc/deploy/torque_adapter.hpp"
#include "robosmc/model/planar_arm.hpp"
#include "support/alloc_counter.hpp"

namespace robosmc {
namespace {

constexpr Eigen::Index kDof = 7;
constexpr double kH = 1e-3;

// PD with gravity compensation on a 7-link planar arm: a controller with a model inside
std::unique_ptr<Controller> pd_with_gravity() {
  auto pd = std::make_unique<PdController>();
  PdParams params = PdParams::defaults(kDof);
  params.gravity_compensation = true;
  const auto err =
      pd->configure(params, std::make_unique<PlanarArm>(PlanarArmParams::uniform(kDof, 0.3, 1.0)));
  EXPECT_FALSE(err) << err->message;
  return pd;
}

SinusoidTrajectory sinusoid() {
  SinusoidParams p;
  p.offset = Vector::LinSpaced(kDof, -0.3, 0.3);
  p.amplitude = Vector::Constant(kDof, 0.4);
  p.omega = Vector::LinSpaced(kDof, 1.0, 3.0);
  p.phase = Vector::Zero(kDof);
  return SinusoidTrajectory(p);
}

// a measured state that moves: what a robot would report at cycle k
void measured_at(long k, std::array<double, kDof>& q, std::array<double, kDof>& dq) {
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double t = static_cast<double>(k) * kH;
    q[i] = 0.1 * std::sin(t + static_cast<double>(i));
    dq[i] = 0.1 * std::cos(t + static_cast<double>(i));
  }
}

bool same_bits(const double* a, const double* b, std::size_t n) {
  return std::memcmp(a, b, n * sizeof(double)) == 0;
}

TEST(TorqueAdapter, EveryArrayFormGivesTheControllersOwnBits) {
  const SinusoidTrajectory trajectory = sinusoid();
  TorqueAdapter with_arrays(pd_with_gravity());
  TorqueAdapter with_vectors(pd_with_gravity());
  TorqueAdapter with_reference(pd_with_gravity());
  with_arrays.set_trajectory(&trajectory);
  with_vectors.set_trajectory(&trajectory);
  auto direct = pd_with_gravity();

  std::array<double, kDof> q{}, dq{}, tau_array{};
  measured_at(0, q, dq);
  JointState x(kDof);
  Reference r(kDof);
  Vector tau_direct(kDof);
  x.q = Eigen::Map<const Vector>(q.data(), kDof);
  x.qdot = Eigen::Map<const Vector>(dq.data(), kDof);
  with_arrays.reset(q.data(), dq.data(), 0.0);
  with_vectors.reset(q.data(), dq.data(), 0.0);
  with_reference.reset(q.data(), dq.data(), 0.0);
  direct->reset(x, 0.0);
  std::vector<double> qv(kDof), dqv(kDof), tau_vector(kDof), tau_raw(kDof);
  for (long k = 0; k < 200; ++k) {
    const double t = static_cast<double>(k) * kH;
    measured_at(k, q, dq);
    qv.assign(q.begin(), q.end());
    dqv.assign(dq.begin(), dq.end());
    x.q = Eigen::Map<const Vector>(q.data(), kDof);
    x.qdot = Eigen::Map<const Vector>(dq.data(), kDof);
    trajectory.evaluate(t, r);
    const Status expected = direct->update({t, x, r}, tau_direct);
    EXPECT_EQ(with_arrays.update(t, q, dq, tau_array), expected);
    EXPECT_EQ(with_vectors.update(t, qv, dqv, tau_vector), expected);
    EXPECT_EQ(with_reference.update(t, q.data(), dq.data(), r.q.data(), r.qdot.data(),
                                    r.qddot.data(), r.qdddot.data(), tau_raw.data()),
              expected);
    ASSERT_TRUE(same_bits(tau_array.data(), tau_direct.data(), kDof)) << "cycle " << k;
    ASSERT_TRUE(same_bits(tau_vector.data(), tau_direct.data(), kDof)) << "cycle " << k;
    ASSERT_TRUE(same_bits(tau_raw.data(), tau_direct.data(), kDof)) << "cycle " << k;
  }
  EXPECT_GT(tau_direct.norm(), 0.0);  // the comparison was of real commands
}

TEST(TorqueAdapter, LimitsClipAndSaySaturated) {
  const SinusoidTrajectory trajectory = sinusoid();
  const Vector limit = Vector::Constant(kDof, 0.5);
  TorqueAdapter adapter(pd_with_gravity(), limit);
  adapter.set_trajectory(&trajectory);
  std::array<double, kDof> q{}, dq{}, tau{};
  q.fill(2.0);  // far from the reference: the PD asks for more than 0.5 N·m on every joint
  adapter.reset(q.data(), dq.data(), 0.0);
  EXPECT_EQ(adapter.update(0.0, q, dq, tau), Status::saturated);
  for (const double v : tau) EXPECT_EQ(std::abs(v), 0.5);
  // within the limits: ok, and unclipped
  TorqueAdapter wide(pd_with_gravity(), Vector::Constant(kDof, 1e9));
  wide.set_trajectory(&trajectory);
  wide.reset(q.data(), dq.data(), 0.0);
  EXPECT_EQ(wide.update(0.0, q, dq, tau), Status::ok);
  EXPECT_GT(std::abs(tau[0]), 0.5);
}

TEST(TorqueAdapter, NonFiniteInputHoldsTheLastCommand) {
  const SinusoidTrajectory trajectory = sinusoid();
  TorqueAdapter adapter(pd_with_gravity());
  adapter.set_trajectory(&trajectory);
  std::array<double, kDof> q{}, dq{}, tau{}, held{};
  measured_at(3, q, dq);
  adapter.reset(q.data(), dq.data(), 0.0);
  ASSERT_EQ(adapter.update(0.0, q, dq, held), Status::ok);
  const double inf = std::numeric_limits<double>::infinity();
  double t = 0.0;  // every call a new sample time (a repeated one is its own guard)
  for (const double bad : {std::nan(""), inf, -inf}) {
    std::array<double, kDof> q_bad = q;
    q_bad[4] = bad;
    tau.fill(7.0);
    EXPECT_EQ(adapter.update(t += kH, q_bad, dq, tau), Status::input_not_finite);
    EXPECT_TRUE(same_bits(tau.data(), held.data(), kDof));
    tau.fill(7.0);  // a non-finite reference too
    std::array<double, kDof> qd = q;
    qd[0] = bad;
    EXPECT_EQ(adapter.update(t += kH, q.data(), dq.data(), qd.data(), nullptr, nullptr, nullptr,
                             tau.data()),
              Status::input_not_finite);
    EXPECT_TRUE(same_bits(tau.data(), held.data(), kDof));
  }
  EXPECT_TRUE(same_bits(adapter.last_command().data(), held.data(), kDof));
}

TEST(TorqueAdapter, WrongSizesAndNullPointersAreSizeMismatch) {
  const SinusoidTrajectory trajectory = sinusoid();
  TorqueAdapter adapter(pd_with_gravity());
  adapter.set_trajectory(&trajectory);
  std::array<double, kDof> q{}, dq{}, held{};
  measured_at(5, q, dq);
  adapter.reset(q.data(), dq.data(), 0.0);
  ASSERT_EQ(adapter.update(0.0, q, dq, held), Status::ok);

  // a std::array of another size: nothing written
  std::array<double, 6> q6{}, dq6{}, tau6{};
  tau6.fill(7.0);
  EXPECT_EQ(adapter.update(kH, q6, dq6, tau6), Status::size_mismatch);
  for (const double v : tau6) EXPECT_EQ(v, 7.0);
  // vectors: a short q holds the command in a tau of the right size; a short tau is untouched
  std::vector<double> qv(q.begin(), q.end()), dqv(dq.begin(), dq.end()), tau(kDof, 7.0);
  std::vector<double> short_q(kDof - 1, 0.0), short_tau(kDof - 1, 7.0);
  EXPECT_EQ(adapter.update(kH, short_q, dqv, tau), Status::size_mismatch);
  EXPECT_TRUE(same_bits(tau.data(), held.data(), kDof));
  EXPECT_EQ(adapter.update(kH, qv, dqv, short_tau), Status::size_mismatch);
  for (const double v : short_tau) EXPECT_EQ(v, 7.0);
  EXPECT_EQ(short_tau.size(), static_cast<std::size_t>(kDof - 1));  // never resized
  // null pointers: the command held where tau is given; a null tau is not written
  std::fill(tau.begin(), tau.end(), 7.0);
  EXPECT_EQ(adapter.update(kH, nullptr, dq.data(), tau.data()), Status::size_mismatch);
  EXPECT_TRUE(same_bits(tau.data(), held.data(), kDof));
  EXPECT_EQ(adapter.update(kH, q.data(), dq.data(), nullptr, nullptr, nullptr, nullptr, tau.data()),
            Status::size_mismatch);
  EXPECT_EQ(adapter.update(kH, q.data(), dq.data(), nullptr), Status::ok);  // computes, no output
}

TEST(TorqueAdapter, RefusesWhatItCannotRun) {
  EXPECT_THROW(TorqueAdapter(nullptr), std::invalid_argument);
  EXPECT_THROW(TorqueAdapter(std::make_unique<PdController>()), std::invalid_argument);
  try {
    TorqueAdapter adapter(pd_with_gravity(), Vector::Constant(3, 1.0));
    ADD_FAILURE() << "a limit of 3 entries for 7 joints was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "TorqueAdapter: torque_limit has 3 entries, the controller 7 joints");
  }
  Vector limit = Vector::Ones(kDof);
  limit[2] = 0.0;
  try {
    TorqueAdapter adapter(pd_with_gravity(), limit);
    ADD_FAILURE() << "a zero limit was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("torque_limit[2] = 0"), std::string::npos) << e.what();
  }
  limit[2] = std::nan("");
  EXPECT_THROW(TorqueAdapter(pd_with_gravity(), limit), std::invalid_argument);
  TorqueAdapter adapter(pd_with_gravity());
  ConstantParams two;
  two.q = Vector::Zero(2);
  const ConstantTrajectory wrong(two);
  EXPECT_THROW(adapter.set_trajectory(&wrong), std::invalid_argument);
}

TEST(TorqueAdapter, ACycleAllocatesNothing) {
  const SinusoidTrajectory trajectory = sinusoid();
  TorqueAdapter adapter(pd_with_gravity(), Vector::Constant(kDof, 0.5));
  adapter.set_trajectory(&trajectory);
  std::array<double, kDof> q{}, dq{}, tau{};
  std::vector<double> qv(kDof), dqv(kDof), tauv(kDof), short_q(2);
  Reference r(kDof);
  test::AllocationScope scope;
  adapter.reset(q.data(), dq.data(), 0.0);
  for (long k = 0; k < 100; ++k) {
    const double t = static_cast<double>(k) * kH;
    measured_at(k, q, dq);
    (void)adapter.update(t, q, dq, tau);
    (void)adapter.update(t, qv, dqv, tauv);
    (void)adapter.update(t, short_q, dqv, tauv);
    trajectory.evaluate(t, r);
    (void)adapter.update(t, q.data(), dq.data(), r.q.data(), r.qdot.data(), nullptr, nullptr,
                         tau.data());
    q[1] = std::nan("");
    (void)adapter.update(t, q, dq, tau);
  }
  EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
}  // namespace robosmc
