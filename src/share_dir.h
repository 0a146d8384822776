// The package's folder of run-time files (config/, urdf/, launch/, test/scenarios/) for the programs
// whose defaults are there: sim_node, walk_probe, bench_sim. No ROS. Never a path compiled in: an
// installed program must not read the source tree, which may be gone or hold another version.
//  1. Installed: the program is <prefix>/lib/omni_gait/NAME and its files are in
//     <prefix>/share/omni_gait, where catkin installs package.xml beside them.
//  2. Otherwise, e.g. in the devel space: `rospack find omni_gait`, i.e. ROS_PACKAGE_PATH of the
//     sourced workspace (the source space there), as $(find omni_gait) in the launch files.
#pragma once

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <string>

namespace omni_gait {

/// The folder, without a trailing '/'; "" with *error saying why when there is none.
inline std::string packageShareDir(std::string* error) {
  struct stat st;
  char exe[4096];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe);
  if (n > 0 && n < static_cast<ssize_t>(sizeof exe)) {
    std::string prefix(exe, static_cast<std::size_t>(n));
    for (int up = 0; up < 3; ++up) prefix = prefix.substr(0, prefix.rfind('/'));  // NAME, omni_gait, lib
    const std::string share = prefix + "/share/omni_gait";
    if (stat((share + "/package.xml").c_str(), &st) == 0) return share;
  }
  std::string out;
  if (FILE* p = popen("rospack find omni_gait 2>/dev/null", "r")) {
    char buf[4096];
    std::size_t k;
    while ((k = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, k);
    const int status = pclose(p);
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !out.empty() && stat(out.c_str(), &st) == 0) return out;
  }
  *error = "cannot find the omni_gait package: not installed (no share/omni_gait beside this program) and "
           "`rospack find omni_gait` fails (source the workspace's setup.bash)";
  return "";
}

}  // namespace omni_gait
