// gait_pattern CLI: header, --pure against the reference implementation, errors.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "reference_gait.h"

namespace {

struct CliRun {
  int status = -1;
  std::string out, err;
};

CliRun run(const std::string& args) {
  const std::string err_file = "/tmp/omni_gait_cli_stderr.txt";
  const std::string cmd = std::string(GAIT_PATTERN_BIN) + " " + args + " 2>" + err_file;
  CliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  char buf[65536];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream e(err_file);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  return r;
}

std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

const char* kHeader =
    "tick,tau,Vx,Vy,Vphi,"
    "r_eta,r_leg_roll,r_leg_pitch,r_leg_yaw,r_foot_roll,r_foot_pitch,"
    "r_hip_yaw,r_hip_roll,r_hip_pitch,r_knee,r_ankle_pitch,r_ankle_roll,"
    "l_eta,l_leg_roll,l_leg_pitch,l_leg_yaw,l_foot_roll,l_foot_pitch,"
    "l_hip_yaw,l_hip_roll,l_hip_pitch,l_knee,l_ankle_pitch,l_ankle_roll";

}  // namespace

TEST(GaitPatternCli, PureAgreesWithTheEquationsOnRandomVelocities) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-1.3, 1.3);
  const ref::Params P;  // Table I, the default config
  for (int trial = 0; trial < 6; ++trial) {
    const double vx = u(rng), vy = u(rng), vphi = u(rng);
    const double dt = trial < 3 ? 0.01 : 0.0125;
    char args[256];
    std::snprintf(args, sizeof args, "--pure --gait-velocity %.17g,%.17g,%.17g --ticks 400 --dt %g%s", vx, vy, vphi, dt,
                  trial == 2 ? " --config " OMNI_GAIT_SOURCE_DIR "/config/dynaped.yaml" : "");
    const CliRun r = run(args);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = parseCsv(r.out);
    ASSERT_EQ(rows.size(), 401u);
    std::string header;
    for (std::size_t i = 0; i < rows[0].size(); ++i) header += (i ? "," : "") + rows[0][i];
    ASSERT_EQ(header, kHeader);
    ref::State s;
    for (int k = 0; k < 400; ++k) {
      const auto& row = rows[k + 1];
      ASSERT_EQ(row.size(), 29u);
      ASSERT_EQ(std::stoi(row[0]), k);
      ref::tick(P, &s, vx, vy, vphi, dt / 0.01);
      ASSERT_NEAR(std::stod(row[1]), s.tau, 1e-9) << "tick " << k;
      ASSERT_NEAR(std::stod(row[2]), s.vx, 1e-9);
      ASSERT_NEAR(std::stod(row[3]), s.vy, 1e-9);
      ASSERT_NEAR(std::stod(row[4]), s.vphi, 1e-9);
      for (int side = 0; side < 2; ++side) {
        const ref::LegOut p = ref::pattern(P, s.tau, s.vx, s.vy, s.vphi, side ? 1.0 : -1.0);
        const auto j = ref::leg(p.eta, p.roll, p.pitch, p.yaw, p.froll, p.fpitch);
        const double expect[12] = {p.eta, p.roll, p.pitch, p.yaw, p.froll, p.fpitch, j[0], j[1], j[2], j[3], j[4], j[5]};
        for (int c = 0; c < 12; ++c) {
          ASSERT_NEAR(std::stod(row[5 + side * 12 + c]), expect[c], 1e-9) << "tick " << k << " column " << rows[0][5 + side * 12 + c];
        }
      }
    }
  }
}

TEST(GaitPatternCli, DefaultModeStartsFromTheHaltPose) {
  const CliRun r = run("--gait-velocity 0.5,0,0 --ticks 50");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = parseCsv(r.out);
  ASSERT_EQ(rows.size(), 51u);
  // Tick 0: barely off the halt pose (eta = C1 = 0.02 within one blend step).
  EXPECT_NEAR(std::stod(rows[1][5]), 0.02, 0.01);
}

TEST(GaitPatternCli, BadInputGivesOneLineExit2AndNoCsv) {
  const char* cases[] = {
      "--gait-velocity 1,0",           "--gait-velocity 1,x,0", "--gait-velocity nan,0,0",
      "--ticks 0",                     "--ticks -5",            "--ticks 3.5",
      "--dt 0",                        "--dt abc",              "--frobnicate",
      "--config /nonexistent.yaml",    "--ticks",               "--pure --stop-at 10",
  };
  for (const char* c : cases) {
    const CliRun r = run(c);
    EXPECT_EQ(r.status, 2) << c;
    EXPECT_TRUE(r.out.empty()) << c;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c << ": " << r.err;
    EXPECT_EQ(r.err.rfind("gait_pattern: error: ", 0), 0u) << r.err;
  }
  // A config that fails validation names the parameter.
  const std::string bad = "/tmp/omni_gait_cli_bad.yaml";
  std::ofstream(bad) << "C21: -2\n";
  const CliRun r = run("--config " + bad);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("C21"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}
