// An outside user of the engine (test_engine_export.cpp): walks forward with Table I for up to 10 s
// of 10 ms ticks. Prints "walking after N ticks" and exits 0 once the engine walks with every joint
// target finite; exits 1 with a line saying why otherwise.
#include <omni_gait/omni_gait.h>

#include <cmath>
#include <cstdio>

int main() {
  omni_gait::GaitEngine engine;
  omni_gait::GaitInput in;
  in.velocity = Eigen::Vector3d(0.5, 0.0, 0.0);
  in.walk = true;
  for (int tick = 1; tick <= 1000; ++tick) {
    const omni_gait::GaitOutput out = engine.step(0.01, in);
    for (int s = 0; s < 2; ++s) {
      for (int j = 0; j < omni_gait::LegJoints::kSize; ++j)
        if (!std::isfinite(out.legs[s][j])) {
          std::printf("tick %d: leg %d joint %d is not finite\n", tick, s, j);
          return 1;
        }
      for (int j = 0; j < omni_gait::ArmJoints::kSize; ++j)
        if (!std::isfinite(out.arms[s][j])) {
          std::printf("tick %d: arm %d joint %d is not finite\n", tick, s, j);
          return 1;
        }
    }
    if (out.state == omni_gait::MotionState::kWalking) {
      std::printf("walking after %d ticks, knee %.4f rad\n", tick, out.legs[0].knee);
      return 0;
    }
  }
  std::printf("not walking after 1000 ticks\n");
  return 1;
}
