// A run's log reduced to display rate for the browser viewer (`pushbench view`).
//
// The binary trajectory format (version 1, docs/viewer.md):
//
//   offset 0   "PBTR"                      magic, 4 bytes
//          4   uint32 little-endian        format version (1)
//          8   uint32                      header length H in bytes
//         12   uint32                      0 (reserved)
//         16   H bytes of UTF-8 JSON       the header, zero-padded to a multiple of 8
//   16+H'      payload                     the arrays the header lists
//
// The header is {"format": "pushbench-trajectory", "version": 1, "frames": F,
// "ticks": N, "stride": S, "control_period": dt, "rate": Hz, "run": {...},
// "arrays": [{"channel", "reduce", "type", "offset", "length"}, ...]}: every
// array is F values of type "f64" or "f32" at a byte offset (a multiple of 8)
// from the start of the payload.
//
// Frame f samples tick k_f = f * S (and the last tick is always the last
// frame). "reduce" says what an array holds for frame f:
//   "sample"  the channel at tick k_f (poses, joint angles: what is drawn);
//   "min", "max"  the extremes over the ticks [k_f, k_{f+1}) (plotted
//             channels), so a one-tick peak survives the reduction.
// "time" is f64 (exact tick times); everything else f32.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "pushbench/host/record/log_reader.hpp"

namespace pb::host {

constexpr int kTrajectoryVersion = 1;

struct TrajectoryOptions {
  double rate_hz = 100.0;  // display rate [Hz]; at most one frame per tick
};

// The ticks the frames sample: 0, S, 2S, ... and rows - 1. Precondition: stride >= 1.
std::vector<std::size_t> frameTicks(std::size_t rows, std::size_t stride);

// Whether a channel is plotted by the viewer and so carries min/max arrays.
bool isPlottedChannel(const std::string& name);

// Whether a channel goes into the trajectory at all (poses, joints, CoM,
// contacts, disturbances, harness, telemetry; not velocities or torques).
bool isExportedChannel(const std::string& name);

// Encode `log` at display rate. `run_json` is a JSON object describing the run
// (scenario, robot, disturbances; written verbatim as the header's "run").
// `control_period` [s] sets the stride: S = max(1, round(1 / (rate * dt))).
// Throws HostError if the log has no rows or no "time" channel.
std::string encodeTrajectory(const LogReader& log, const std::string& run_json, double control_period,
                             const TrajectoryOptions& opt = {});

// One run folder (docs/cli.md `run`) ready for the viewer.
struct RunForView {
  std::filesystem::path dir;
  std::string label;        // the name shown on the page
  std::string urdf_path;    // the robot's URDF, absolute
  std::string run_json;     // the header's "run" object
  double control_period = 0;
};

// Reads scenario.yaml and summary.json of `dir`. The URDF is `robot_override`
// if not empty, else the first existing of: the robot summary.json records,
// the scenario's robot resolved against the folder of the scenario file the
// run was made from (summary.json "scenario.file"), then against `dir`.
// `label` names the run on the page (default: the folder name). Throws
// HostError naming the file and the problem.
RunForView describeRun(const std::filesystem::path& dir, const std::string& robot_override = "",
                       const std::string& label = "");

// The run folders `path` stands for: itself if it holds a log, else (a
// `compare` or `sweep` folder) its sub-folders holding a log, depth first in
// name order. Throws HostError if there is none.
std::vector<std::filesystem::path> runFoldersOf(const std::filesystem::path& path);

}  // namespace pb::host
