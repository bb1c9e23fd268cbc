// Issue 14 rows that need a running program: signals during `run` and
// `simulate` (rows 8, 9) and the new-indicator scaffold compiling for every
// accepted name (row 17). The other rows are in test_cli_catalogue.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "cli_util.hpp"

namespace fs = std::filesystem;
using dsc::test::run_cli;
using dsc::test::TempFolder;

namespace {

std::string long_config() {
  std::string seeds = "[1";
  for (int i = 2; i <= 80; ++i) seeds.append(", ").append(std::to_string(i));
  return std::string(
             "name: long\n"
             "sensors: [{name: sonar, plugin: sonar_cone}]\n"
             "indicators: [{plugin: total}]\n"
             "runs: [{name: narrow, world: '") +
         DSC_SOURCE_DIR + "/configs/worlds/narrow.yaml', seeds: " + seeds + "]}]\n" +
         "sampling: {first_m: 1.0, every_m: 0.5, count: 3}\noutput: {dir: out}\n";
}

// Starts `dsconflict ARGS` in `dir`, sends `sig` after `delay` seconds and
// returns its exit status (-1 if it died of a signal).
int run_and_signal(const fs::path& dir, const std::string& args, const char* sig,
                   const char* delay) {
  const std::string cmd = "cd '" + dir.string() + "' && sh -c \"'" + std::string(DSC_CLI) + "' " +
                          args + " & p=\\$!; sleep " + delay + "; kill -" + sig +
                          R"( \$p; wait \$p" >/dev/null 2>&1)";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

void expect_only(const fs::path& dir, const std::vector<std::string>& names) {
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << "left behind: " << e.path();
  }
}

TEST(Reliability, HangupAndQuitStopARunLikeInterrupt) {
  for (const char* sig : {"HUP", "QUIT", "TERM"}) {
    SCOPED_TRACE(sig);
    TempFolder t(std::string("sig_") + sig);
    t.write("long.yaml", long_config());
    const int code = run_and_signal(t.path(), "run --quiet --jobs 1 long.yaml", sig, "0.5");
    if (code == 0) GTEST_SKIP() << "the run finished within 0.5 s; nothing to interrupt";
    EXPECT_EQ(code, 130);
    expect_only(t.path(), {"long.yaml"});
  }
}

TEST(Reliability, InterruptedSimulateLeavesNothing) {
  TempFolder t("sim_int");
  // A long trajectory so that the simulation is still running at 0.3 s.
  std::ifstream in(std::string(DSC_SOURCE_DIR) + "/configs/worlds/narrow.yaml");
  std::stringstream s;
  s << in.rdbuf();
  std::string w = s.str();
  w.replace(w.find("distance_m: 6.0"), 15, "distance_m: 900");
  w.replace(w.find("[0, -0.9], [11.2, -0.9], [11.2, 0.9], [0, 0.9]"), 46,
            "[0, -0.9], [1000, -0.9], [1000, 0.9], [0, 0.9]");
  for (const char* a : {"to: [11.2, -0.9]", "to: [11.2, 0.9]"}) {
    std::string b = a;
    b.replace(b.find("11.2"), 4, "1000");
    w.replace(w.find(a), std::string(a).size(), b);
  }
  t.write("long.yaml", w);
  for (const char* sig : {"INT", "HUP"}) {
    SCOPED_TRACE(sig);
    const int code = run_and_signal(t.path(), "simulate long.yaml --out OUT --quiet", sig, "0.3");
    if (code == 0) GTEST_SKIP() << "the simulation finished within 0.3 s";
    EXPECT_GT(code, 128);
    if (fs::exists(t.path() / "OUT")) expect_only(t.path() / "OUT", {});
  }
}

TEST(Reliability, NewIndicatorScaffoldCompilesForAcceptedNames) {
  // "cell" made `struct Cell` inside `class Cell`; the others are names that
  // look like the scaffold's identifiers or namespaces.
  for (const char* name : {"cell", "indicator", "dsc", "my_plugins", "cell_sums2"}) {
    SCOPED_TRACE(name);
    TempFolder t(std::string("scaffold_") + name);
    const auto r = run_cli(std::string("new-indicator ") + name + " --dir s", t.path());
    ASSERT_EQ(r.status, 0) << r.output;
    const std::string cmd = std::string("'") + DSC_CXX + "' -std=c++20 -fsyntax-only -I'" +
                            DSC_SOURCE_DIR + "/core/include' '" +
                            (t.path() / "s" / (std::string(name) + ".cpp")).string() + "' 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  for (const char* bad : {"class", "int", "cell_sums", "bad__name", "x_", "Cell"}) {
    TempFolder t(std::string("scaffold_bad"));
    const auto r = run_cli(std::string("new-indicator ") + bad + " --dir s", t.path());
    EXPECT_EQ(r.status, 2) << bad << ": " << r.output;
    EXPECT_FALSE(fs::exists(t.path() / "s")) << bad;
  }
}

}  // namespace
