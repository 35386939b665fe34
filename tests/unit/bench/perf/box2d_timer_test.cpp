// Every executable that links the emulator gets the no-op Box2D profiling timer (it costs a
// clock read per Box2D phase otherwise: ~30 % of the plant's time natively, 1000x in UML).
// b2Timer is what b2World::Step calls through the PLT, so this executable's definition is the
// one libbox2d uses too.
#include <gtest/gtest.h>

#include <box2d/b2_timer.h>

#include <chrono>
#include <thread>

namespace {

TEST(Box2dProfileTimer, IsTheNoOpInExecutablesLinkingTheEmulator) {
  b2Timer timer;
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  // The library's timer would read about 5 ms here.
  EXPECT_EQ(timer.GetMilliseconds(), 0.0F);
}

}  // namespace
