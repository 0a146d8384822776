// walk_probe: an open-loop (or, with --feedback, closed-loop) walking experiment in-process,
// without ROS. The options, the trace's columns and the exit status: walk_probe_run.h; the run
// itself: walk_probe_run.cpp (also behind the Python binding's omni_gait.walk_probe).
#include <cstdio>
#include <string>
#include <vector>

#include "walk_probe_run.h"

int main(int argc, char** argv) {
  omni_gait::probe::TextSink out(stdout);
  omni_gait::probe::ProbeIo io;
  io.out = &out;
  try {
    return omni_gait::probe::runWalkProbe(std::vector<std::string>(argv + 1, argv + argc), io);
  } catch (const omni_gait::probe::ProbeError& e) {
    std::fflush(stdout);
    std::fprintf(stderr, "walk_probe: error: %s\n", e.what());
    return 2;
  }
}
