// `pushbench view RUN_DIR ...`: the viewer page (world/viewer) with the runs'
// trajectories and URDFs inlined, served on 127.0.0.1 or written to a file.
// The page is the same in both cases: one self-contained HTML document that
// needs no network (the served page is the --static file sent over HTTP).
#include "commands.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#ifdef PUSHBENCH_HAVE_HTTPLIB
#include <httplib.h>
#endif

#include "pushbench/host/util/errors.hpp"
#include "pushbench/host/record/run_folder.hpp"
#include "pushbench/host/record/log_reader.hpp"
#include "pushbench/host/report/plot_style.hpp"
#include "pushbench/host/util/text_file.hpp"
#include "pushbench/host/report/trajectory.hpp"

namespace fs = std::filesystem;
using pb::host::HostError;
using pb::host::UsageError;

namespace pb::cli {

namespace {

// The name the page's data block is found by in the built viewer.html.
const char* kDataMarker = "/*PUSHBENCH-DATA*/null";

std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string o;
  o.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
    o += k[v >> 18];
    o += k[(v >> 12) & 63];
    o += k[(v >> 6) & 63];
    o += k[v & 63];
  }
  if (i < in.size()) {
    unsigned v = static_cast<unsigned char>(in[i]) << 16;
    if (i + 1 < in.size()) v |= static_cast<unsigned char>(in[i + 1]) << 8;
    o += k[v >> 18];
    o += k[(v >> 12) & 63];
    o += i + 1 < in.size() ? k[(v >> 6) & 63] : '=';
    o += '=';
  }
  return o;
}

// The built page: next to the build's viewer output, or installed under share/.
fs::path findViewerPage() {
  if (const char* env = std::getenv("PUSHBENCH_VIEWER_HTML"); env && *env) return env;
  std::vector<fs::path> c;
#ifdef PUSHBENCH_VIEWER_HTML
  c.push_back(PUSHBENCH_VIEWER_HTML);
#endif
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) c.push_back(exe.parent_path().parent_path() / "share/pushbench/viewer/viewer.html");
  for (const auto& p : c)
    if (fs::is_regular_file(p, ec)) return p;
  throw HostError(
      "pushbench view: the viewer page was not built (world/viewer needs node and npm when configuring; "
      "see docs/cli.md \"view\")");
}

// Mesh files a URDF names, keyed by the filename attribute as written:
// package://PKG/rest is looked up in the nearest folder named PKG at or above
// the URDF's folder, or a folder PKG inside one of those; a relative
// path against the URDF's folder.
std::map<std::string, std::string> meshesOf(const std::string& urdf_text, const fs::path& urdf) {
  std::map<std::string, std::string> out;
  static const std::regex re("filename\\s*=\\s*\"([^\"]+)\"");
  for (std::sregex_iterator it(urdf_text.begin(), urdf_text.end(), re), end; it != end; ++it) {
    const std::string name = (*it)[1];
    if (out.count(name)) continue;
    fs::path file;
    if (name.rfind("package://", 0) == 0) {
      const std::string rest = name.substr(10);
      const std::string pkg = rest.substr(0, rest.find('/'));
      const std::string sub = rest.find('/') == std::string::npos ? "" : rest.substr(rest.find('/') + 1);
      for (fs::path d = urdf.parent_path(); !d.empty(); d = d.parent_path()) {
        if (d.filename() == pkg) {
          file = d / sub;
          break;
        }
        std::error_code ec;
        if (fs::is_directory(d / pkg, ec)) {
          file = d / pkg / sub;
          break;
        }
        if (d == d.parent_path()) break;
      }
    } else if (name.rfind("file://", 0) == 0) {
      file = name.substr(7);
    } else {
      file = fs::path(name).is_absolute() ? fs::path(name) : urdf.parent_path() / name;
    }
    std::error_code ec;
    if (file.empty() || !fs::is_regular_file(file, ec))
      throw HostError(urdf.string() + ": mesh '" + name + "' not found" + (file.empty() ? "" : " (" + file.string() + ")"));
    out[name] = pb::host::readTextFile(file.string());
  }
  return out;
}

// The controller label a run is drawn in the colour of (plot_style.hpp), as the batch that made it
// names it: OUT/<label>/ of a compare, OUT/<label>/<point>/ of a sweep or threshold,
// OUT/runs/<label>/<hash>/ of a campaign; a run of its own by its controller's name.
std::string colorKey(const fs::path& run_dir) {
  const fs::path d = fs::absolute(run_dir).lexically_normal();
  std::error_code ec;
  const auto has = [&](const fs::path& dir, const char* file) { return fs::is_regular_file(dir / file, ec); };
  if (has(d.parent_path(), "compare.csv")) return d.filename().string();
  const fs::path batch = d.parent_path().parent_path();
  if (has(batch, "sweep.csv") || has(batch, "threshold.csv") || has(batch.parent_path(), "campaign.csv"))
    return d.parent_path().filename().string();
  // summary.json's controller.name, read as JSON: run_record.hpp would bring Eigen into this file,
  // after httplib.h, whose system headers define `_res`, a name Eigen uses.
  try {
    std::ifstream in(d / "summary.json");
    return nlohmann::json::parse(in).at("controller").at("name").get<std::string>();
  } catch (const std::exception&) {
    return d.filename().string();
  }
}

std::string buildPage(const std::vector<fs::path>& dirs, const std::string& robot, const pb::host::TrajectoryOptions& opt) {
  std::string page = pb::host::readTextFile(findViewerPage().string());
  const std::size_t at = page.find(kDataMarker);
  if (at == std::string::npos) throw HostError("viewer.html: no data marker (rebuild the viewer)");
  // Runs are named by their folder, or parent/folder where folder names repeat (sweep runs).
  std::vector<std::string> labels;
  for (const auto& d : dirs) labels.push_back(fs::absolute(d).lexically_normal().filename().string());
  for (std::size_t i = 0; i < dirs.size(); ++i)
    if (std::count(labels.begin(), labels.end(), fs::absolute(dirs[i]).lexically_normal().filename().string()) > 1)
      labels[i] = fs::absolute(dirs[i]).lexically_normal().parent_path().filename().string() + "/" + labels[i];
  std::vector<std::string> keys;
  for (const auto& d : dirs) keys.push_back(colorKey(d));
  const pb::host::Palette palette(keys);
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const pb::host::RunForView run = pb::host::describeRun(dirs[i], robot, labels[i]);
    const auto log = pb::host::openRunLog(dirs[i]);
    const std::string traj = pb::host::encodeTrajectory(*log, run.run_json, run.control_period, opt);
    const std::string urdf = pb::host::readTextFile(run.urdf_path);
    nlohmann::ordered_json meshes = nlohmann::ordered_json::object();
    for (const auto& [name, bytes] : meshesOf(urdf, run.urdf_path)) meshes[name] = base64(bytes);
    runs.push_back(nlohmann::ordered_json{
        {"label", run.label}, {"color", palette.color(keys[i])}, {"urdf", base64(urdf)}, {"trajectory", base64(traj)}, {"meshes", meshes}});
  }
  // Invalid UTF-8 in a label or a mesh name is replaced: the page must still load.
  std::string data = nlohmann::ordered_json{{"version", 1}, {"runs", runs}}.dump(
      -1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
  // Inside <script>, "</" would end the element; JSON allows "<\/".
  for (std::size_t p = 0; (p = data.find("</", p)) != std::string::npos; p += 3) data.replace(p, 2, "<\\/");
  return page.replace(at, std::strlen(kDataMarker), data);
}

}  // namespace

namespace {

struct ViewOptions {
  std::vector<std::string> paths;
  std::string out, robot;
  bool static_page = false;
  int port = 8765;
  pb::host::TrajectoryOptions trajectory;
};

int runView(const ViewOptions& o) {
  const std::vector<std::string>& paths = o.paths;
  const std::string& out = o.out;
  const bool static_page = o.static_page || !out.empty();
  const int port = o.port;
  std::vector<fs::path> dirs;
  for (const auto& p : paths)
    for (const auto& d : pb::host::runFoldersOf(p)) dirs.push_back(d);
  const std::string page = buildPage(dirs, o.robot, o.trajectory);

  if (static_page) {
    const fs::path file = out.empty() ? fs::path(paths[0]) / "view.html" : fs::path(out);
    pb::host::claimOutputFile(file.string());
    std::ofstream f(file, std::ios::binary);
    if (!f || !f.write(page.data(), static_cast<std::streamsize>(page.size())))
      throw HostError(file.string() + ": cannot write the page");
    std::printf("written: %s (%zu run%s, %.1f MB)\n", file.string().c_str(), dirs.size(), dirs.size() == 1 ? "" : "s",
                static_cast<double>(page.size()) / 1e6);
    return 0;
  }
#ifdef PUSHBENCH_HAVE_HTTPLIB
  httplib::Server svr;
  svr.Get("/", [&](const httplib::Request&, httplib::Response& res) { res.set_content(page, "text/html; charset=utf-8"); });
  const int bound = port == 0 ? svr.bind_to_any_port("127.0.0.1") : (svr.bind_to_port("127.0.0.1", port) ? port : -1);
  if (bound < 0) throw HostError("view: --port " + std::to_string(port) + ": cannot listen on 127.0.0.1 (in use?)");
  std::printf("pushbench view: %zu run%s at http://127.0.0.1:%d/  (Ctrl-C stops)\n", dirs.size(),
              dirs.size() == 1 ? "" : "s", bound);
  std::printf("  from another machine: ssh -N -L %d:127.0.0.1:%d <this host>, then open http://127.0.0.1:%d/\n",
              bound, bound, bound);
  std::fflush(stdout);
  if (!svr.listen_after_bind()) throw HostError("view: the server stopped with an error");
  return 0;
#else
  throw UsageError("view: this build has no HTTP server (libcpp-httplib-dev); use --static");
#endif
}

}  // namespace

void registerView(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand("view", "replay runs in the browser (3D robot, pushes, contact forces, plots)");
  cmd->add_option("RUN_DIR", o->paths, "a run folder (pushbench run), or a compare/sweep folder: all runs in it")
      ->required()
      ->expected(1, -1);
  cmd->add_flag("--static", o->static_page,
                "write a self-contained page (no server) to --out, default view.html in the first RUN_DIR given");
  cmd->add_option("--out", o->out, "where the page is written (implies --static)")->type_name("FILE");
  cmd->add_option("--port", o->port, "serve the page on http://127.0.0.1:N/ (0 picks a free port)")
      ->type_name("N")
      ->default_val(8765)
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--rate", o->trajectory.rate_hz,
                  "display rate of the exported trajectory (every tick's extremes are kept for the plotted channels)")
      ->type_name("HZ")
      ->default_val(o->trajectory.rate_hz)
      ->check(CLI::Validator(
          [](std::string& v) {
            char* end = nullptr;
            const double x = std::strtod(v.c_str(), &end);
            return *end == '\0' && x > 0.0 && x <= 1e6 ? std::string() : "must be in (0, 1e6] Hz, got " + v;
          },
          "(0, 1e6]"));
  cmd->add_option("--robot", o->robot, "the robot's URDF, if the run's scenario no longer finds it")->type_name("URDF");
  cmd->footer(
      "From another machine: ssh -L 8765:127.0.0.1:8765 HOST, then open http://127.0.0.1:8765/.\n"
      "\n"
      "examples:\n"
      "  pushbench view runs/draco2_hang-joint_pd --static\n"
      "\n"
      "exit codes: 0 the page was written or served, 2 bad input (a folder without runs, a missing URDF)");
  cmd->callback([o, &exit_code] { exit_code = runView(*o); });
}

}  // namespace pb::cli
