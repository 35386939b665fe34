// Box2D 2.4.1 times every b2World::Step for its b2Profile with b2Timer, which reads
// gettimeofday() about 19 times per millisecond of simulation: about 30 % of the plant's time
// natively, and inside User-Mode Linux (the vcan runs, ci/vcan-uml), where every read is a
// trapped system call of about 250 us on a loaded 2-core machine, 1000 times slower (2 s of
// simulation: 11 ms natively, 10.8 s in UML; 23 ms with these definitions). Nothing reads the
// profile and Box2D has no switch to turn it off, so every executable that links the emulator
// defines the timer as a no-op (emulator/plant/CMakeLists.txt puts this object on their link
// lines): libbox2d calls b2Timer through its PLT, so definitions in the executable take
// precedence over the library's.
#include <box2d/b2_timer.h>

b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) {}

void b2Timer::Reset() {}

float b2Timer::GetMilliseconds() const { return 0.0F; }
