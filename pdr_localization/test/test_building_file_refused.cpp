// ~building_file on the real node programs (attitude_node, step_node, step_length_node,
// particle_filter), started against the rostest's master: an explicit parameter that contradicts
// test/data/loop_building.yaml stops the node with exit status 1 and a message naming the
// parameter, its value, the file and the file's value; one that agrees is accepted (the node runs
// until the test interrupts it); a bad file stops it naming the file and the field.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <string>

namespace {

const std::string kFile = PDR_TEST_DATA_DIR "/loop_building.yaml";

struct NodeRun {
  int status = -1;  // exit status; 124: still running when interrupted
  std::string output;
};

// The node `exe` as node `name` with `args` (private parameters _p:=v), interrupted after
// `seconds` if still running; stdout and stderr together.
NodeRun runNode(const std::string& exe, const std::string& name, const std::string& args,
                double seconds = 4.0) {
  const std::string cmd = "timeout -s INT " + std::to_string(seconds) + " " + exe +
                          " __name:=" + name + " " + args + " 2>&1";
  NodeRun r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 512> buf;
  while (fgets(buf.data(), buf.size(), pipe)) r.output += buf.data();
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

const std::string kAttitude = PDR_DEVEL_LIB "/pdr_fusion/attitude_node";
const std::string kSteps = PDR_DEVEL_LIB "/pdr_fusion/step_node";
const std::string kStepLength = PDR_DEVEL_LIB "/pdr_fuzzy/step_length_node";
const std::string kFilter = PDR_DEVEL_LIB "/pdr_localization/particle_filter";

TEST(BuildingFile, ContradictingParameterIsRefusedNamingBoth) {
  struct Case {
    std::string exe, name, arg, value, what;  // what: the file's part and value
  };
  const Case cases[] = {
      {kAttitude, "refused_attitude", "placement", "handheld", "placement sets it to waist"},
      {kAttitude, "refused_attitude_gain", "heading/mag_gain", "0.05",
       "magnetic start heading (its constants are fitted with it) sets it to 0"},
      {kSteps, "refused_steps", "steps/method", "combined",
       "step_method sets it to forward_velocity"},
      {kStepLength, "refused_step_length", "kim_k", "0.6", "step_constant sets it to 0.65"},
      {kStepLength, "refused_walker_height", "walker_height", "1.75",
       "step_constant (fitted for no walker height) sets it to 0"},
      {kStepLength, "refused_model", "model", "fuzzy", "step_model sets it to kim"},
      {kFilter, "refused_filter", "heading_offset_mean", "0.5",
       "heading_offset_mean sets it to 0.02"},
      {kFilter, "refused_filter_field", "mag_observation", "false",
       "mag_north_yaw and mag_sigma sets it to true"},
  };
  for (const Case& c : cases) {
    const NodeRun r =
        runNode(c.exe, c.name, "_building_file:=" + kFile + " _" + c.arg + ":=" + c.value);
    // Words are shown quoted, numbers and flags as they are.
    const bool word = c.value != "false" && !std::isdigit(static_cast<unsigned char>(c.value[0]));
    const std::string message = "parameter /" + c.name + "/" + c.arg + " = " +
                                (word ? "'" + c.value + "'" : c.value) +
                                " conflicts with building file " + kFile + ", whose " + c.what;
    EXPECT_EQ(r.status, 1) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos)
        << c.name << ": expected \"" << message << "\" in:\n"
        << r.output;
  }
}

TEST(BuildingFile, AgreeingParametersAreAccepted) {
  const std::string f = "_building_file:=" + kFile + " ";
  // Interrupted while running (timeout's 124), not stopped by the file (1).
  const NodeRun a =
      runNode(kAttitude, "agreeing_attitude",
              f + "_placement:=waist _heading/mag_gain:=0 _heading/use_magnetometer:=true");
  EXPECT_EQ(a.status, 124) << a.output;
  const NodeRun s = runNode(kStepLength, "agreeing_step_length",
                            f + "_model:=kim _kim_k:=0.65 _walker_height:=0.0");
  EXPECT_EQ(s.status, 124) << s.output;
  // 1.5708 as the file gives it; a prior sigma typed as 0.30.
  const NodeRun p = runNode(kFilter, "agreeing_filter",
                            f + "_mag_north_yaw:=1.5708 _heading_offset_sigma:=0.30 "
                                "_heading_offset_prior:=true");
  EXPECT_EQ(p.status, 124) << p.output;
}

TEST(BuildingFile, BadFileStopsTheNodeNamingFileAndField) {
  const std::string bad = ::testing::TempDir() + "building_file_refused_bad.yaml";
  std::ofstream(bad) << "walks: 3\nplacement: waist\nstep_method: forward_velocity\n"
                        "step_model: fuzzy\nstep_constant: 0.65\nstep_scale: 1.0\n"
                        "heading_offset_mean: 0.0\nheading_offset_sigma: 0.3\n";
  for (const auto& [exe, name] : {std::pair{kAttitude, "bad_attitude"},
                                  {kStepLength, "bad_step_length"},
                                  {kFilter, "bad_filter"}}) {
    const NodeRun r = runNode(exe, name, "_building_file:=" + bad);
    EXPECT_EQ(r.status, 1) << name << ": " << r.output;
    EXPECT_NE(r.output.find("parameter /" + std::string(name) + "/building_file: " + bad +
                            ": field 'step_model' = 'fuzzy' is not kim, weinberg, constant or "
                            "height"),
              std::string::npos)
        << r.output;
  }
  const NodeRun missing = runNode(kSteps, "missing_steps", "_building_file:=/nonexistent/b.yaml");
  EXPECT_EQ(missing.status, 1) << missing.output;
  EXPECT_NE(missing.output.find("parameter /missing_steps/building_file: /nonexistent/b.yaml: "
                                "cannot open the building file"),
            std::string::npos)
      << missing.output;
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_building_file_refused");
  ros::NodeHandle nh;  // the master is up
  return RUN_ALL_TESTS();
}
