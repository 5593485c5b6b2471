// The lock-free mailbox between the control thread and the simulated robot: the newest value,
// never a torn one, in one thread and across two (ThreadSanitizer pass: label threads).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <atomic>
#include <thread>

#include "robosmc/core/triple_buffer.hpp"

namespace robosmc {
namespace {

TEST(TripleBuffer, ReaderTakesTheNewestPublishedValue) {
  TripleBuffer<int> box(-1);
  EXPECT_FALSE(box.refresh());
  EXPECT_EQ(box.front(), -1);
  box.back() = 1;
  box.publish();
  EXPECT_TRUE(box.refresh());
  EXPECT_EQ(box.front(), 1);
  EXPECT_FALSE(box.refresh());  // nothing new: the value stays
  EXPECT_EQ(box.front(), 1);
  box.back() = 2;
  box.publish();
  box.back() = 3;  // replaces 2 before the reader took it
  box.publish();
  EXPECT_TRUE(box.refresh());
  EXPECT_EQ(box.front(), 3);
  for (int i = 4; i < 20; ++i) {  // the three slots rotate without losing the newest
    box.back() = i;
    box.publish();
    if (i % 3 == 0) {
      EXPECT_TRUE(box.refresh());
      EXPECT_EQ(box.front(), i);
    }
  }
  EXPECT_TRUE(box.refresh());
  EXPECT_EQ(box.front(), 19);
}

TEST(TripleBuffer, TwoThreadsSeeWholeValuesInOrder) {
  constexpr int kValues = 20000;
  constexpr Eigen::Index kSize = 16;
  TripleBuffer<Eigen::VectorXd> box(Eigen::VectorXd::Constant(kSize, -1.0));
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (int i = 0; i < kValues; ++i) {
      box.back().setConstant(static_cast<double>(i));  // every entry the same: a torn one shows
      box.publish();
    }
    done.store(true, std::memory_order_release);
  });
  double last = -1.0;
  long torn = 0, backwards = 0, taken = 0;
  for (;;) {
    const bool finished = done.load(std::memory_order_acquire);
    if (box.refresh()) {
      ++taken;
      const Eigen::VectorXd& v = box.front();
      if ((v.array() != v[0]).any()) ++torn;
      if (v[0] < last) ++backwards;
      last = v[0];
    } else if (finished) {
      break;  // the writer's last publish happened before `done`: nothing is left to take
    }
  }
  writer.join();
  EXPECT_EQ(torn, 0);
  EXPECT_EQ(backwards, 0);
  EXPECT_GT(taken, 0);
  EXPECT_EQ(box.front()[0], static_cast<double>(kValues - 1));  // the last one arrives
}

}  // namespace
}  // namespace robosmc
