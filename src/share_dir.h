// The package's folder of run-time files (config/, urdf/, launch/, scenarios/) for the programs
// whose defaults are there: sim_node, walk_probe, bench_sim. No ROS. Never a path compiled in: an
// installed program must not read the source tree, which may be gone or hold another version.
//  1. Installed: the program is <prefix>/lib/omni_gait/NAME and its files are in
//     <prefix>/share/omni_gait, where catkin installs package.xml beside them.
//  2. In a catkin devel space: the program is <devel>/lib/omni_gait/NAME, and <devel>/.catkin lists
//     the workspace's source spaces (catkin writes it): <src>/omni_gait, whether or not the
//     workspace is sourced (the devel space is made to run from its sources).
//  3. Otherwise: `rospack find omni_gait`, i.e. ROS_PACKAGE_PATH of the sourced workspace, as
//     $(find omni_gait) in the launch files.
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
  auto chomp = [](std::string* s) {  // a line's end, as files and commands write it
    while (!s->empty() && (s->back() == '\n' || s->back() == '\r')) s->pop_back();
  };
  char exe[4096];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe);
  if (n > 0 && n < static_cast<ssize_t>(sizeof exe)) {
    std::string prefix(exe, static_cast<std::size_t>(n));
    for (int up = 0; up < 3; ++up) prefix = prefix.substr(0, prefix.rfind('/'));  // NAME, omni_gait, lib
    const std::string share = prefix + "/share/omni_gait";
    if (stat((share + "/package.xml").c_str(), &st) == 0) return share;
    if (FILE* f = std::fopen((prefix + "/.catkin").c_str(), "r")) {  // a devel space
      char buf[4096];
      const std::size_t k = std::fread(buf, 1, sizeof buf - 1, f);
      std::fclose(f);
      std::string spaces(buf, k);
      std::size_t from = 0;
      while (from <= spaces.size()) {
        std::size_t to = spaces.find(';', from);
        if (to == std::string::npos) to = spaces.size();
        std::string src = spaces.substr(from, to - from);
        chomp(&src);
        if (!src.empty() && stat((src + "/omni_gait/package.xml").c_str(), &st) == 0) return src + "/omni_gait";
        from = to + 1;
      }
    }
  }
  std::string out;
  if (FILE* p = popen("rospack find omni_gait 2>/dev/null", "r")) {
    char buf[4096];
    std::size_t k;
    while ((k = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, k);
    const int status = pclose(p);
    chomp(&out);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !out.empty() && stat(out.c_str(), &st) == 0) return out;
  }
  *error = "cannot find the omni_gait package: not installed (no share/omni_gait beside this program) and "
           "`rospack find omni_gait` fails (source the workspace's setup.bash)";
  return "";
}

}  // namespace omni_gait
