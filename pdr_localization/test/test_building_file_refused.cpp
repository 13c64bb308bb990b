// ~building_file on the real node programs (attitude_node, step_node, step_length_node,
// particle_filter), started against the rostest's master: an explicit parameter that contradicts
// test/data/loop_building.yaml stops the node with exit status 1 and a message naming the
// parameter, its value, the file and the file's value; one that agrees is accepted (the node runs
// until the test interrupts it); a bad file stops it naming the file and the field. The same for
// the nodelets, each loaded by a nodelet_pipeline of its own (the manager exits 1 when a nodelet
// refuses). A node shows what it took from the file on its private parameters; on a later start
// those are its own (another file replaces them; with none the node stops naming them), and one
// set to another value since is refused as any other.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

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
const std::string kManager = PDR_DEVEL_LIB "/pdr_launch/nodelet_pipeline";

using Params = std::vector<std::pair<std::string, XmlRpc::XmlRpcValue>>;

// The nodelet `type` as /`name`, loaded by a nodelet_pipeline of its own; its parameters are set
// on the server first (a manager's command line sets only the manager's own).
NodeRun runNodelet(const std::string& type, const std::string& name, const Params& params) {
  for (const auto& [key, value] : params) ros::param::set("/" + name + "/" + key, value);
  XmlRpc::XmlRpcValue nodelets;
  nodelets[name] = type;
  ros::param::set("/" + name + "_manager/nodelets", nodelets);
  return runNode(kManager, name + "_manager", "");
}

// The server's parameter `name` as text ("" when absent): words as they are, flags as true or
// false, numbers to 15 digits.
std::string onServer(const std::string& name) {
  using V = XmlRpc::XmlRpcValue;
  V v;
  if (!ros::param::get(name, v)) return "";
  switch (v.getType()) {
    case V::TypeString:
      return static_cast<std::string>(v);
    case V::TypeBoolean:
      return static_cast<bool>(v) ? "true" : "false";
    case V::TypeDouble: {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.15g", static_cast<double>(v));
      return buf;
    }
    default:
      return v.toXml();
  }
}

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

TEST(BuildingFile, ContradictingParameterRefusesTheNodelet) {
  struct Case {
    std::string type, name, arg;
    XmlRpc::XmlRpcValue value;
    std::string shown, what;
  };
  const Case cases[] = {
      {"pdr_fusion/AttitudeNodelet", "refused_attitude_nodelet", "placement", "handheld",
       "'handheld'", "placement sets it to waist"},
      {"pdr_fusion/StepNodelet", "refused_steps_nodelet", "steps/method", "combined", "'combined'",
       "step_method sets it to forward_velocity"},
      {"pdr_fuzzy/StepLengthNodelet", "refused_step_length_nodelet", "kim_k", 0.6, "0.6",
       "step_constant sets it to 0.65"},
      {"pdr_localization/ParticleFilterNodelet", "refused_filter_nodelet", "mag_observation", false,
       "false", "mag_north_yaw and mag_sigma sets it to true"},
  };
  for (const Case& c : cases) {
    const NodeRun r = runNodelet(c.type, c.name, {{"building_file", kFile}, {c.arg, c.value}});
    const std::string message = "parameter /" + c.name + "/" + c.arg + " = " + c.shown +
                                " conflicts with building file " + kFile + ", whose " + c.what;
    EXPECT_EQ(r.status, 1) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos)
        << c.name << ": expected \"" << message << "\" in:\n"
        << r.output;
  }
  // A bad file too.
  const NodeRun missing = runNodelet("pdr_fuzzy/StepLengthNodelet", "missing_step_length_nodelet",
                                     {{"building_file", "/nonexistent/b.yaml"}});
  EXPECT_EQ(missing.status, 1) << missing.output;
  EXPECT_NE(missing.output.find("parameter /missing_step_length_nodelet/building_file: "
                                "/nonexistent/b.yaml: cannot open the building file"),
            std::string::npos)
      << missing.output;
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
  // What each took from the file and was not given is on the server too.
  EXPECT_EQ(onServer("/agreeing_attitude/steps/method"), "forward_velocity");
  EXPECT_EQ(onServer("/agreeing_attitude/heading/mag_initial_yaw"), "true");
  EXPECT_EQ(onServer("/agreeing_filter/heading_offset_mean"), "0.02");
  EXPECT_EQ(onServer("/agreeing_filter/mag_observation"), "true");
  // Given explicitly: the node's mirror does not claim them.
  EXPECT_EQ(onServer("/agreeing_filter/building_applied/mag_north_yaw"), "");
  EXPECT_EQ(onServer("/agreeing_filter/building_applied/mag_sigma"), "0.5");
  const NodeRun n = runNodelet("pdr_fusion/StepNodelet", "agreeing_steps_nodelet",
                               {{"building_file", kFile}, {"placement", "waist"}});
  EXPECT_EQ(n.status, 124) << n.output;
  EXPECT_EQ(onServer("/agreeing_steps_nodelet/steps/method"), "forward_velocity");
  EXPECT_EQ(onServer("/agreeing_steps_nodelet/heading/mag_gain"), "0");
}

TEST(BuildingFile, TakenValuesAreTheNodesOwnOnTheNextStart) {
  const std::string other = ::testing::TempDir() + "building_file_refused_other.yaml";
  std::ofstream(other) << "walks: 3\nplacement: waist\nstep_method: combined\nstep_model: kim\n"
                          "step_constant: 0.65\nstep_scale: 1.0\nheading_offset_mean: 0.0\n"
                          "heading_offset_sigma: 0.3\n";
  const std::string ns = "/restarted_steps/", method = ns + "steps/method";
  NodeRun r = runNode(kSteps, "restarted_steps", "_building_file:=" + kFile);
  EXPECT_EQ(r.status, 124) << r.output;
  EXPECT_EQ(onServer(method), "forward_velocity");
  // Another file: what the node wrote is its own, replaced by the new file's, not refused.
  r = runNode(kSteps, "restarted_steps", "_building_file:=" + other);
  EXPECT_EQ(r.status, 124) << r.output;
  EXPECT_EQ(onServer(method), "combined");
  EXPECT_EQ(onServer(ns + "building_applied/steps/method"), "combined");
  // Set to another value since: explicit, refused as any other.
  ros::param::set(method, std::string("forward_velocity"));
  r = runNode(kSteps, "restarted_steps", "_building_file:=" + other);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("parameter " + method +
                          " = 'forward_velocity' conflicts with building "
                          "file " +
                          other + ", whose step_method sets it to combined"),
            std::string::npos)
      << r.output;
  // No file now: what the node took from one still stands, and it stops naming each.
  ros::param::del(ns + "building_file");
  ros::param::del(method);
  r = runNode(kSteps, "restarted_steps", "");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(
      r.output.find("parameters " + ns + "heading/mag_gain = 0, " + ns +
                    "heading/mag_hard_iron = 'none', " + ns + "heading/mag_initial_yaw = true, " +
                    ns + "heading/use_magnetometer = true, " + ns +
                    "placement = 'waist' are what this node took from a building file on "
                    "an earlier start (" +
                    ns +
                    "building_applied), and no building file "
                    "sets them now: delete them, or start the master anew"),
      std::string::npos)
      << r.output;
  // Deleted as the message says: the node runs on its defaults and drops its mirror.
  for (const char* name : {"heading/mag_gain", "heading/mag_hard_iron", "heading/mag_initial_yaw",
                           "heading/use_magnetometer", "placement"}) {
    ros::param::del(ns + name);
  }
  r = runNode(kSteps, "restarted_steps", "");
  EXPECT_EQ(r.status, 124) << r.output;
  EXPECT_EQ(onServer(ns + "building_applied/steps/method"), "");
  // A file that does not set what the earlier one did (Weinberg's constant, not Kim's).
  const std::string weinberg = ::testing::TempDir() + "building_file_refused_weinberg.yaml";
  std::ofstream(weinberg) << "walks: 3\nplacement: waist\nstep_method: forward_velocity\n"
                             "step_model: weinberg\nstep_constant: 0.5\nstep_scale: 1.0\n"
                             "heading_offset_mean: 0.0\nheading_offset_sigma: 0.3\n";
  r = runNode(kStepLength, "restarted_step_length", "_building_file:=" + kFile);
  EXPECT_EQ(r.status, 124) << r.output;
  EXPECT_EQ(onServer("/restarted_step_length/kim_k"), "0.65");
  r = runNode(kStepLength, "restarted_step_length", "_building_file:=" + weinberg);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("parameter /restarted_step_length/kim_k = 0.65 is what this node took "
                          "from a building file on an earlier start "
                          "(/restarted_step_length/building_applied), and building file " +
                          weinberg + " does not set it now: delete it, or start the master anew"),
            std::string::npos)
      << r.output;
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

// A file whose walks were read with their own hard-iron offset removed over the whole recording
// (pdr_fit_building --mag-hard-iron walk): its field constants suit no live reading of the field.
TEST(BuildingFile, HardIronWalkFileStopsTheFusionNodes) {
  const std::string walk = ::testing::TempDir() + "building_file_refused_hard_iron.yaml";
  {
    std::ifstream in(kFile);
    std::ofstream(walk) << in.rdbuf() << "mag_hard_iron: walk\n";
  }
  for (const auto& [exe, name] :
       {std::pair{kAttitude, "hard_iron_attitude"}, {kSteps, "hard_iron_steps"}}) {
    const NodeRun r = runNode(exe, name, "_building_file:=" + walk);
    EXPECT_EQ(r.status, 1) << name << ": " << r.output;
    EXPECT_NE(r.output.find("parameter /" + std::string(name) +
                            "/heading/mag_hard_iron = 'walk': each walk's own hard-iron offset is "
                            "fitted over the whole recording (pdr_offline --mag-hard-iron walk); "
                            "a node cannot see the walk ahead (building file " +
                            walk + " says its walks were read so"),
              std::string::npos)
        << r.output;
  }
  // The file's other components read the field in no way of their own: they start.
  const NodeRun r = runNode(kStepLength, "hard_iron_step_length", "_building_file:=" + walk, 2.0);
  EXPECT_EQ(r.status, 124) << r.output;
  // Given the phone's offset (known beforehand, heading/mag_offset) the fusion nodes start on
  // the same file; on the loop's own file (mag_hard_iron absent: none, the raw readings) the
  // offset is refused.
  XmlRpc::XmlRpcValue offset;
  offset.setSize(3);
  offset[0] = 1e-5;
  offset[1] = -2e-5;
  offset[2] = 0.0;
  for (const auto& [exe, name] :
       {std::pair{kAttitude, "known_offset_attitude"}, {kSteps, "known_offset_steps"}}) {
    ros::param::set("/" + std::string(name) + "/heading/mag_offset", offset);
    const NodeRun known = runNode(exe, name, "_building_file:=" + walk, 3.0);
    EXPECT_EQ(known.status, 124) << name << ": " << known.output;
    // The running estimate started from it reads the field as the file's walks were read.
    const NodeRun started =
        runNode(exe, name, "_building_file:=" + walk + " _heading/mag_hard_iron:=running", 3.0);
    EXPECT_EQ(started.status, 124) << name << ": " << started.output;
    ros::param::del("/" + std::string(name) + "/heading/mag_hard_iron");  // _p:= stays set
    const NodeRun raw = runNode(exe, name, "_building_file:=" + kFile);
    EXPECT_EQ(raw.status, 1) << name << ": " << raw.output;
    EXPECT_NE(raw.output.find("parameter /" + std::string(name) +
                              "/heading/mag_offset conflicts with building file " + kFile +
                              " (its mag_hard_iron: none"),
              std::string::npos)
        << raw.output;
    ros::param::del("/" + std::string(name));
    // Without the offset, running against the walk file is a contradiction as any other.
    const NodeRun unstarted =
        runNode(exe, name, "_building_file:=" + walk + " _heading/mag_hard_iron:=running");
    EXPECT_EQ(unstarted.status, 1) << name << ": " << unstarted.output;
    EXPECT_NE(unstarted.output.find("/heading/mag_hard_iron = 'running' conflicts with building "
                                    "file " +
                                    walk),
              std::string::npos)
        << unstarted.output;
    ros::param::del("/" + std::string(name));
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_building_file_refused");
  ros::NodeHandle nh;  // the master is up
  return RUN_ALL_TESTS();
}
