// The engine as a CMake package (cmake/engine_only.cmake, cmake/omni_gait-extras.cmake.in):
//  - PlainInstall: this repository configured with plain CMake and catkin hidden, installed into a
//    temporary prefix; then test/packaging/app, an outside project with find_package(omni_gait) and
//    omni_gait::engine, configured against that prefix, built and run (it must walk).
//  - CatkinDevelSpace: the same outside project against this workspace's devel space, whose
//    omni_gaitConfig.cmake is catkin's (omni_gait::engine comes from the CFG_EXTRAS file).
// Every step runs in a scratch folder of the build tree; a failing step prints its whole output.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

namespace {

const std::string kSource = OMNI_GAIT_SOURCE_DIR;
const std::string kWork = ENGINE_EXPORT_WORK_DIR;
const std::string kCmake = CMAKE_COMMAND_BIN;

struct Step {
  int status = -1;
  std::string out;  // stdout and stderr
};

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// Runs a shell command with stdout and stderr captured. The inner builds are their own: no make
// job server or flags of catkin_make's make (MAKEFLAGS), and no CMAKE_PREFIX_PATH of the catkin
// environment, so that each step finds only what it names.
Step sh(const std::string& cmd) {
  const std::string full = "env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL -u CMAKE_PREFIX_PATH " + cmd + " 2>&1";
  Step r;
  FILE* p = popen(full.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

bool exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

std::string readFile(const std::string& path) {
  std::ifstream f(path);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

#define ASSERT_RUN_OK(run, what) \
  ASSERT_EQ((run).status, 0) << (what) << " failed; its output:\n" << (run).out

// Configures (with `args`), builds and runs test/packaging/app against `prefix` in `build`;
// `config_dir` is where its omni_gaitConfig.cmake must have been found.
void buildAndRunApp(const std::string& prefix, const std::string& build, const std::string& config_dir,
                    const std::string& args = "") {
  const Step configure = sh(kCmake + " -S " + quoted(kSource + "/test/packaging/app") + " -B " + quoted(build) +
                           " -DCMAKE_PREFIX_PATH=" + quoted(prefix) + " -DCMAKE_CXX_COMPILER=" + quoted(CXX_COMPILER) +
                           args);
  ASSERT_RUN_OK(configure, "configuring the outside project against " + prefix);
  EXPECT_NE(configure.out.find("omni_gait config: " + config_dir + "\n"), std::string::npos)
      << "find_package(omni_gait) found another config than " << config_dir << ":\n" << configure.out;
  const Step build_app = sh(kCmake + " --build " + quoted(build));
  ASSERT_RUN_OK(build_app, "building the outside project");
  const Step app = sh(quoted(build + "/app"));
  ASSERT_RUN_OK(app, "running the outside project");
  EXPECT_EQ(app.out.rfind("walking after ", 0), 0u) << app.out;
}

TEST(EngineExport, PlainInstall) {
  const std::string build = kWork + "/engine-build", prefix = kWork + "/prefix";
  ASSERT_RUN_OK(sh("rm -rf " + quoted(kWork) + " && mkdir -p " + quoted(kWork)), "making " + kWork);

  // catkin is installed here (/usr): hide it, as on a machine without ROS.
  const Step configure = sh(kCmake + " -S " + quoted(kSource) + " -B " + quoted(build) +
                           " -DCMAKE_DISABLE_FIND_PACKAGE_catkin=TRUE -DCMAKE_INSTALL_PREFIX=" + quoted(prefix) +
                           " -DCMAKE_CXX_COMPILER=" + quoted(CXX_COMPILER));
  ASSERT_RUN_OK(configure, "configuring the engine alone (no catkin)");
  EXPECT_NE(configure.out.find("the header-only engine alone"), std::string::npos) << configure.out;
  EXPECT_FALSE(exists(kSource + "/CMakeCache.txt")) << "the plain build wrote into the source tree";
  ASSERT_RUN_OK(sh(kCmake + " --build " + quoted(build) + " --target install"), "installing the engine");

  const std::string cmake_dir = prefix + "/share/omni_gait/cmake";
  for (const std::string f : {"/include/omni_gait/omni_gait.h", "/include/omni_gait/detail/fast_trig.h",
                              "/share/omni_gait/cmake/omni_gaitConfig.cmake",
                              "/share/omni_gait/cmake/omni_gaitConfigVersion.cmake",
                              "/share/omni_gait/cmake/omni_gait-targets.cmake"})
    EXPECT_TRUE(exists(prefix + f)) << "not installed: " << prefix + f;
  // A relocatable package: the exported target names no folder of this machine's build.
  const std::string targets = readFile(cmake_dir + "/omni_gait-targets.cmake");
  EXPECT_NE(targets.find("omni_gait::engine"), std::string::npos) << targets;
  EXPECT_EQ(targets.find(kSource), std::string::npos) << "the exported target holds the source tree:\n" << targets;
  EXPECT_EQ(targets.find(kWork), std::string::npos) << "the exported target holds an absolute path:\n" << targets;

  buildAndRunApp(prefix, kWork + "/app-build", cmake_dir);
}

TEST(EngineExport, CatkinDevelSpace) {
  const std::string devel = CATKIN_DEVEL_PREFIX_DIR;
  ASSERT_TRUE(exists(devel + "/share/omni_gait/cmake/omni_gait-extras.cmake"));
  // catkin's config runs catkin's Python: this build's interpreter, not the first python3 on PATH.
  buildAndRunApp(devel, kWork + "/app-devel-build", devel + "/share/omni_gait/cmake",
                 " -DPYTHON_EXECUTABLE=" + quoted(PYTHON_EXECUTABLE_BIN));
}

}  // namespace
