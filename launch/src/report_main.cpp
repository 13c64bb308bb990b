// pdr_report: figures and a Markdown summary of a recorded walk (see pdr_launch/report.h).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "pdr_driver/command_line.h"
#include "pdr_launch/report.h"
#include "pdr_launch/ros/report_bag_reader.h"

namespace {

const char* kUsage =
    "usage: pdr_report RESULT.bag|DIR --out REPORT_DIR [--ns WALKER_NS] [--reference REF.csv]\n"
    "Reads a result bag (demo.launch record:=..., record.launch, or DIR/result.bag of\n"
    "./pdr offline) and writes REPORT_DIR/report.md with report_trajectory.png (over the map\n"
    "when the bag has one), report_attitude.png (roll, pitch), report_steps.png (forward\n"
    "velocity with the detected steps), report_step_length.png (length, frequency, strength per\n"
    "step) and report_heading.png: names no other tool writes, so REPORT_DIR may be the run's\n"
    "own folder (./pdr report DIR --out DIR keeps offline's trajectory.png).\n"
    "  --ns         the walker's namespace when the bag holds several (e.g. --ns alice)\n"
    "  --reference  known positions (CSV with t, x, y in the map frame: ./pdr import\n"
    "               --waypoints-out, ./pdr simulate --truth): the estimate's error at their\n"
    "               times, in report.md and on report_trajectory.png\n";

}  // namespace

int main(int argc, char** argv) {
  std::string input, out, ns, reference;
  pdr_driver::CommandLine cli("pdr_report", argc, argv, kUsage);
  while (cli.next()) {
    if (cli.is("--out")) {
      out = cli.value();
    } else if (cli.is("--ns")) {
      ns = cli.value();
    } else if (cli.is("--reference")) {
      reference = cli.value();
    } else if (cli.isOption()) {
      cli.unknown();
    } else if (input.empty()) {
      input = cli.arg();
    } else {
      cli.fail("more than one input ('" + input + "', '" + cli.arg() + "')");
    }
  }
  if (input.empty() || out.empty()) cli.fail("an input and --out are required");
  try {
    std::string bag = input;
    if (std::filesystem::is_directory(input)) {
      bag = (std::filesystem::path(input) / "result.bag").string();
      if (!std::filesystem::exists(bag)) {
        std::cerr << "pdr_report: " << input << " is a folder without result.bag\n";
        return 1;
      }
    }
    pdr_launch::ReportData data = pdr_launch::readReportBag(bag, ns);
    if (!reference.empty()) data.reference = pdr_launch::readReferencePoints(reference);
    const pdr_launch::ReportSummary s = pdr_launch::writeReport(data, out);
    std::printf("steps: %zu, distance: %.2f m, duration: %.1f s\n", s.steps, s.distance,
                s.duration);
    if (s.reference) {
      const pdr_launch::ReferenceComparison& c = *s.reference;
      std::printf(
          "error at %zu reference points: median %.2f m, 90th percentile %.2f m, max %.2f m "
          "(%zu before the first estimate, not compared; %zu after the last)\n",
          c.errors.size(), c.median, c.p90, c.max, c.before_track, c.after_track);
      if (c.errors.size() == c.after_track && !data.poses.empty())
        std::printf(
            "note: no reference time falls within the estimate's span [%.3f, %.3f] s: are the "
            "reference and the recording in the same time base?\n",
            data.poses.front().t, data.poses.back().t);
    }
    std::printf("wrote %s/report.md", out.c_str());
    for (const std::string& f : s.figures) std::printf(", %s", f.c_str());
    std::printf("\n");
    for (const std::string& f : s.removed)
      std::printf("removed %s/%s of an earlier report (not drawn from this bag)\n", out.c_str(),
                  f.c_str());
    for (const std::string& n : data.notes) std::printf("note: %s\n", n.c_str());
  } catch (const std::exception& e) {
    std::cerr << "pdr_report: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
