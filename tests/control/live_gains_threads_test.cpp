// Gains changed from another thread while the controller runs (control/live_gains.hpp): 10⁴
// requests during a run, each taken whole and in order (ThreadSanitizer pass: label threads).
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "robosmc/control/live_gains.hpp"
#include "robosmc/control/pd.hpp"

namespace robosmc {
namespace {

TEST(LiveGainsThreads, TenThousandRequestsFromAnotherThreadArriveWholeAndInOrder) {
  constexpr int kRequests = 10000;
  constexpr Eigen::Index kJoints = 7;
  PdController pd;
  ASSERT_FALSE(pd.configure(PdParams::defaults(kJoints)));
  LiveGains<PdController> live(pd);
  ASSERT_FALSE(live.set_blend_time(0.01));
  const JointState x(kJoints);
  Reference r(kJoints);
  r.q.setConstant(0.1);
  Vector tau(kJoints);
  pd.reset(x, 0.0);

  // request i: kp = 100 + i, kd = kp / 10 on every joint; a torn set would mix two requests
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (int i = 1; i <= kRequests; ++i) {
      const double kp = 100.0 + i;
      EXPECT_FALSE(live.request({Vector::Constant(kJoints, kp), Vector::Constant(kJoints, kp / 10)}));
      if (i % 64 == 0) std::this_thread::yield();
    }
    done.store(true, std::memory_order_release);
  });

  double last_kp = 100.0;
  long k = 0, torn = 0, backwards = 0, not_finite = 0;
  auto sample = [&] {
    if (live.apply()) {
      const PdGains g = pd.gains();
      const double kp = g.kp[0];
      torn += !(g.kp.array() == kp).all() || !(g.kd.array() == kp / 10).all();
      backwards += kp < last_kp;
      last_kp = kp;
    }
    not_finite += pd.update({static_cast<double>(k++) * 1e-3, x, r}, tau) != Status::ok ||
                  !tau.allFinite();
  };
  while (!done.load(std::memory_order_acquire)) sample();
  writer.join();
  sample();  // the last request, if the loop had not taken it yet
  EXPECT_EQ(torn, 0);
  EXPECT_EQ(backwards, 0);
  EXPECT_EQ(not_finite, 0);
  EXPECT_EQ(last_kp, 100.0 + kRequests);  // the newest is never lost
  EXPECT_GE(live.applied(), 1);
  EXPECT_LE(live.applied(), kRequests);
  std::printf("%ld samples took %ld of the %d requests (the newest each time)\n", k, live.applied(),
              kRequests);
}

}  // namespace
}  // namespace robosmc
