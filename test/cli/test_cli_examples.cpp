// Every example the command line shows (each command's `--help` footer) and
// every example in docs/cli.md runs and exits 0 in the order shown, with
// short durations via --set so the suite stays fast, each writing its own
// output folder and none removing what an earlier one wrote; every option a
// command's help lists is described in that command's section of docs/cli.md.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "scratch.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kSrc = PB_SOURCE_DIR;
const std::string kExe = PB_PUSHBENCH;
const pbtest::Scratch kScratch(fs::temp_directory_path(), "pb_cli_examples_");
// The commands whose --help examples run here (a few seconds each).
const std::vector<std::string> kCommands = {"run",       "compare", "sweep",  "list", "model inspect",
                                            "threshold", "view",    "export", "bound"};
// Every command, for the options docs/cli.md must name: campaign and tune examples run minutes-long
// studies, so their examples are run by their own tests (test_campaign, test_tune), not here.
const std::vector<std::string> kEveryCommand = [] {
  std::vector<std::string> all = kCommands;
  all.insert(all.end(), {"campaign", "tune"});
  return all;
}();

struct Proc {
  int status;
  std::string out;
};

// Runs "pushbench ARGS" in the source folder (the examples use paths relative to it).
Proc pushbench(const std::string& args) {
  const fs::path out = kScratch.fresh("output.txt");
  const std::string cmd = "cd '" + kSrc + "' && '" + kExe + "' " + args + " > '" + out.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(out);
  std::stringstream s;
  s << in.rdbuf();
  fs::remove(out);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128, s.str()};
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string l; std::getline(s, l);) out.push_back(l);
  return out;
}

// The example lines of a help text: "  pushbench ..." after "examples:".
std::vector<std::string> helpExamples(const std::string& help) {
  std::vector<std::string> ex;
  bool in = false;
  for (const auto& l : lines(help)) {
    if (l == "examples:") in = true;
    else if (in && l.rfind("  pushbench ", 0) == 0) ex.push_back(l.substr(12));
    else if (in) in = false;
  }
  return ex;
}

// The lines of docs/cli.md's ```sh blocks (runnable examples, one command a line).
std::vector<std::string> docExamples(const std::string& doc) {
  std::vector<std::string> ex;
  bool in = false;
  for (const auto& l : lines(doc)) {
    if (l == "```sh") in = true;
    else if (l.rfind("```", 0) == 0) in = false;
    else if (in && l.rfind("pushbench ", 0) == 0) ex.push_back(l.substr(10));
  }
  return ex;
}

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The value of `--NAME VALUE` or `--NAME=VALUE` in an example, "" if absent.
std::string optionValue(const std::string& example, const std::string& name) {
  std::stringstream words(example);
  for (std::string w; words >> w;) {
    if (w == name && (words >> w)) return w;
    if (w.rfind(name + "=", 0) == 0) return w.substr(name.size() + 1);
  }
  return "";
}

// The folder an example writes (its --out, else the command's default,
// docs/cli.md), "" for a command that writes none of its own.
std::string outputFolder(const std::string& example) {
  std::stringstream words(example);
  std::string cmd, scenario;
  words >> cmd >> scenario;
  const std::string out = optionValue(example, "--out");
  if (cmd == "run") {
    if (!out.empty()) return out;
    return "runs/" + fs::path(scenario).stem().string() + "-" + optionValue(example, "--controller");
  }
  if (cmd == "compare" || cmd == "sweep" || cmd == "threshold")
    return out.empty() ? "runs/" + cmd + "-" + fs::path(scenario).stem().string() : out;
  return "";
}

// Every file under `dir` (recursively, not following the links to the sources).
std::set<std::string> filesUnder(const fs::path& dir) {
  std::set<std::string> out;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it)
    if (it->is_regular_file() && !it->is_symlink()) out.insert(fs::relative(it->path(), dir).string());
  return out;
}

// Runs `examples` as printed, one after the other, in a fresh folder that
// links the sources' scenarios/ and robots/: short runs (--set duration=...;
// a `run` lasts 2.5 s, as long as the export example reads), nothing else
// changed. Each example writes its own output folder (a `--resume` one
// extends an earlier sweep's), and no example removes a file an earlier one
// wrote: the examples are safe to run in the order they are shown.
fs::path runInPrintedOrder(const std::vector<std::string>& examples, const std::string& name) {
  const fs::path dir = kScratch.fresh(name);
  fs::create_directories(dir);
  for (const char* tree : {"scenarios", "robots"}) fs::create_directory_symlink(fs::path(kSrc) / tree, dir / tree);
  std::set<std::string> before, folders;
  for (const auto& example : examples) {
    SCOPED_TRACE("pushbench " + example);
    const std::string cmd = example.substr(0, example.find(' '));
    std::string args = example;
    if (cmd == "run") args += " --set duration=2.5 --quiet";
    if (cmd == "compare" || cmd == "sweep" || cmd == "threshold") args += " --set duration=0.02";
    const std::string folder = outputFolder(example);
    if (!folder.empty()) {
      const bool resumes = example.find(" --resume") != std::string::npos;
      EXPECT_EQ(folders.count(folder), resumes ? 1u : 0u)
          << (resumes ? "resumes no earlier sweep's folder " : "writes the output folder of an earlier example: ") << folder;
      folders.insert(folder);
    }
    const fs::path out = dir / "output.txt";
    const int status = std::system(("cd '" + dir.string() + "' && '" + kExe + "' " + args + " > output.txt 2>&1").c_str());
    const std::string text = slurp(out.string());
    fs::remove(out);
    // A build without node has no viewer page; `view` says so (docs/cli.md "view").
    if (cmd == "view" && text.find("the viewer page was not built") != std::string::npos) continue;
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << text;
    const std::set<std::string> after = filesUnder(dir);
    for (const auto& f : before) EXPECT_TRUE(after.count(f)) << "removed " << f << ", written by an earlier example";
    before = after;
  }
  return dir;
}

// The ```python block of docs/cli.md.
std::string docPython(const std::string& doc) {
  const std::size_t at = doc.find("```python\n");
  if (at == std::string::npos) return "";
  const std::size_t from = at + 10;
  return doc.substr(from, doc.find("```", from) - from);
}

// Runs `script` with `python` in `dir`; its exit status and output.
Proc python(const std::string& python, const fs::path& dir, const std::string& script) {
  std::ofstream(dir / "snippet.py") << script;
  const std::string cmd = "cd '" + dir.string() + "' && '" + python + "' snippet.py > py.txt 2>&1";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128, slurp((dir / "py.txt").string())};
}

}  // namespace

TEST(CliExamples, HelpExamplesRunInPrintedOrder) {
  std::vector<std::string> examples;
  for (const auto& c : kCommands) {
    const Proc h = pushbench(c + " --help");
    ASSERT_EQ(h.status, 0) << c << "\n" << h.out;
    const auto ex = helpExamples(h.out);
    EXPECT_FALSE(ex.empty()) << c << " --help shows no example";
    examples.insert(examples.end(), ex.begin(), ex.end());
  }
  runInPrintedOrder(examples, "help");
}

TEST(CliExamples, DocExamplesRunInPrintedOrder) {
  const auto doc = docExamples(slurp(kSrc + "/docs/cli.md"));
  EXPECT_GE(doc.size(), kCommands.size());
  const fs::path dir = runInPrintedOrder(doc, "doc");
  // The pandas snippet, as printed, on the run the first example wrote: with Debian's interpreter,
  // and from a virtual environment made from it with its packages visible (docs/cli.md "Run log").
  const std::string script = docPython(slurp(kSrc + "/docs/cli.md"));
  ASSERT_NE(script.find("runs/draco2_hang-joint_pd/log.h5"), std::string::npos) << script;
  const std::string debian = "/usr/bin/python3";
  if (python(debian, dir, "import h5py, pandas\n").status != 0) {
    GTEST_SKIP() << debian << " has no h5py/pandas (Debian python3-h5py, python3-pandas): the snippet is not run";
  }
  const Proc direct = python(debian, dir, script);
  EXPECT_EQ(direct.status, 0) << direct.out;
  EXPECT_NE(direct.out.find("base.pos.z"), std::string::npos) << direct.out;
  const fs::path venv = dir / "venv";
  ASSERT_EQ(std::system((debian + " -m venv --system-site-packages --without-pip '" + venv.string() + "'").c_str()), 0);
  const Proc in_venv = python((venv / "bin" / "python").string(), dir, script);
  EXPECT_EQ(in_venv.status, 0) << in_venv.out;
  EXPECT_EQ(in_venv.out, direct.out);
}

// The output folder the order check assigns each example.
TEST(CliExamples, OutputFoldersOfExamples) {
  EXPECT_EQ(outputFolder("run scenarios/draco2_hang.yaml --controller joint_pd --set duration=8"),
            "runs/draco2_hang-joint_pd");
  EXPECT_EQ(outputFolder("run scenarios/draco2_hang.yaml --controller=joint_pd"), "runs/draco2_hang-joint_pd");
  EXPECT_EQ(outputFolder("compare scenarios/x.yaml --controller a --out runs/c"), "runs/c");
  EXPECT_EQ(outputFolder("sweep scenarios/x.yaml --controller a"), "runs/sweep-x");
  EXPECT_EQ(outputFolder("view runs/x --static"), "");
}

// `bound` refuses what it cannot bound with one line and exit 2.
TEST(CliExamples, BoundBadInputIsOneLineAndExitTwo) {
  const fs::path existing = kScratch.fresh("exists.csv");
  std::ofstream(existing) << "mine\n";
  const std::pair<std::string, std::string> cases[] = {
      {"bound scenarios/draco2_hang.yaml --direction y --window 1,2", "has no walking: section"},
      {"bound scenarios/valkyrie_walk.yaml --window 6.5,8.5", "give --direction"},
      {"bound scenarios/valkyrie_walk_push.yaml --direction z", "--direction: 'z' is not"},
      {"bound scenarios/valkyrie_walk_push.yaml --window 8.5,6.5", "--window: needs 0 <= T0 < T1"},
      {"bound scenarios/valkyrie_walk_push.yaml --window 40,41", "--window: starts after the walk"},
      {"bound scenarios/valkyrie_walk_push.yaml --csv " + existing.string(), "exists; remove it"},
  };
  for (const auto& [args, message] : cases) {
    const Proc p = pushbench(args);
    EXPECT_EQ(p.status, 2) << args << "\n" << p.out;
    EXPECT_EQ(lines(p.out).size(), 1u) << args << "\n" << p.out;
    EXPECT_NE(p.out.find(message), std::string::npos) << args << "\n" << p.out;
  }
  std::ifstream in(existing);
  std::string kept;
  std::getline(in, kept);
  EXPECT_EQ(kept, "mine");  // not overwritten
}

TEST(CliExamples, EveryOptionInHelpIsInTheDocs) {
  const std::string doc = slurp(kSrc + "/docs/cli.md");
  for (const auto& c : kEveryCommand) {
    // The command's section: from "## `<command>`" to the next "## ".
    const std::string title = "## `" + c + "`";
    const std::size_t at = doc.find(title);
    ASSERT_NE(at, std::string::npos) << "docs/cli.md has no section " << title;
    const std::string section = doc.substr(at, doc.find("\n## ", at + 1) - at);
    const Proc h = pushbench(c + " --help");
    const std::regex option(R"(^\s+(-[a-z]|--[a-z][a-z_-]*)(,|\s|$))");
    std::smatch m;
    for (const auto& l : lines(h.out)) {
      if (!std::regex_search(l, m, option)) continue;
      const std::string o = m[1].str();
      if (o == "-h" || o == "--help") continue;
      EXPECT_NE(section.find("`" + o), std::string::npos) << c << ": " << o << " not in " << title;
    }
  }
}

// The comparison docs/cli.md shows: one plugin twice under two labels, one of them with its own --set,
// the configuration of each in the table and compare.md; each controller in its palette colour, and the
// adaptive gains as panels per gain kind.
TEST(CliExamples, OnePluginTwiceWithItsOwnSet) {
  const fs::path out = kScratch.fresh("laws");
  const Proc p = pushbench("compare scenarios/draco2_push_stand.yaml --controller wblc_adaptive --controller wblc_fixed "
                           "--controller wblc_adaptive@inv --set inv:controller.adaptation.law=invariant --set duration=0.2 "
                           "--out " + out.string());
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_NE(p.out.find("wblc_adaptive: robots/draco2/paper/wblc_adaptive.yaml + controller.adaptation.law=invariant"),
            std::string::npos) << p.out;
  EXPECT_NE(slurp((out / "inv" / "controller.yaml").string()).find("law: invariant"), std::string::npos);
  EXPECT_EQ(slurp((out / "wblc_adaptive" / "controller.yaml").string()).find("law: invariant"), std::string::npos);
  const std::string md = slurp((out / "compare.md").string());
  EXPECT_NE(md.find("| inv | wblc_adaptive | robots/draco2/paper/wblc_adaptive.yaml + controller.adaptation.law=invariant |"),
            std::string::npos) << md;
  EXPECT_NE(md.find("| wblc_fixed | wblc_fixed | robots/draco2/paper/wblc.yaml |"), std::string::npos) << md;
  // The legend of com_y.svg: wblc_adaptive red and wblc_fixed blue although listed first and second.
  const std::string com = slurp((out / "com_y.svg").string());
  for (const auto& [label, color] : {std::pair<std::string, std::string>{"wblc_adaptive", "#d62728"}, {"wblc_fixed", "#1f77b4"}}) {
    const std::size_t at = com.find(">" + label + "</text>");
    ASSERT_NE(at, std::string::npos) << label;
    const std::size_t line = com.rfind("<line", at);
    EXPECT_NE(com.substr(line, at - line).find("stroke=\"" + color + "\""), std::string::npos) << label;
  }
  // Gains: one panel per gain kind (kp_h, kd_h), the right leg dashed.
  const std::string gains = slurp((out / "gains_wblc_adaptive.svg").string());
  std::size_t panels = 0;
  for (std::size_t at = gains.find("<svg y=\""); at != std::string::npos; at = gains.find("<svg y=\"", at + 1)) ++panels;
  EXPECT_EQ(panels, 2u);
  EXPECT_NE(gains.find("gains kp_h - wblc_adaptive"), std::string::npos);
  EXPECT_NE(gains.find("gains kd_h - wblc_adaptive"), std::string::npos);
  EXPECT_NE(gains.find("stroke-dasharray=\"6 3\""), std::string::npos);
}

// What the command line prints, as docs/cli.md says it: `run`'s four-line summary with `n/a` and no
// unit for a metric that is not available, `campaign`'s required CAMPAIGN, `export`'s exit codes and
// its refusal of a time range without a row, and every inline example in its command's section.
TEST(CliExamples, PrintedTextIsAsDocumented) {
  const fs::path out = kScratch.fresh("short_run");
  const Proc r = pushbench("run scenarios/draco2_hang.yaml --controller joint_pd --set duration=0.5 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(lines(r.out).size(), 4u) << r.out;
  EXPECT_NE(r.out.find("IAE n/a, d_max n/a, peak deviation n/a, settling n/a,"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("n/a m"), std::string::npos) << r.out;
  const std::string doc = slurp(kSrc + "/docs/cli.md");
  EXPECT_NE(doc.find("prints a four-line summary"), std::string::npos);

  // export: a range with no row is refused (exit 2, nothing written); the help says the exit codes.
  const Proc e = pushbench("export " + out.string() + " --csv --from 3 --to 4 --out " + (out / "late.csv").string());
  EXPECT_EQ(e.status, 2) << e.out;
  EXPECT_NE(e.out.find("export: --from 3 --to 4: no row of " + out.string() + " in that range (its log covers [0, 0.499] s)"),
            std::string::npos) << e.out;
  EXPECT_FALSE(fs::exists(out / "late.csv"));
  EXPECT_NE(pushbench("export --help").out.find("exit codes: 0 written, 2 bad input"), std::string::npos);

  // campaign's usage: CAMPAIGN is required (the hidden --task form aside).
  const std::string campaign = pushbench("campaign --help").out;
  EXPECT_NE(campaign.find("Usage: pushbench campaign CAMPAIGN [OPTIONS]"), std::string::npos) << campaign;
  EXPECT_EQ(campaign.find("[CAMPAIGN]"), std::string::npos) << campaign;

  // Each inline "Example: `pushbench CMD ...`" of docs/cli.md stands in the section of CMD.
  std::string section;
  for (const auto& l : lines(doc)) {
    if (l.rfind("## `", 0) == 0) section = l.substr(4, l.find('`', 4) - 4);
    for (std::size_t at = l.find("xample: `pushbench "); at != std::string::npos; at = l.find("xample: `pushbench ", at + 1)) {
      const std::string cmd = l.substr(at + 19, l.find(' ', at + 19) - at - 19);
      EXPECT_EQ(cmd, section) << "an example of `" << cmd << "` in the section of `" << section << "`: " << l;
    }
  }
  // docs/abi.md says what compare plots of the gains.
  EXPECT_EQ(slurp(kSrc + "/docs/abi.md").find("plots the first ten"), std::string::npos);
}

// `sweep` and `threshold` take the same per-controller forms as `compare`: the labelled controller's
// runs, and only they, get its --set, and the reports say so.
TEST(CliExamples, PerControllerSetOnSweepAndThreshold) {
  const fs::path sweep = kScratch.fresh("label_sweep");
  const Proc s = pushbench("sweep scenarios/draco2_hang.yaml --controller joint_pd --controller joint_pd@soft "
                           "--set soft:controller.kp.lKnee=100 --set duration=0.01,0.02 --out " + sweep.string());
  ASSERT_EQ(s.status, 0) << s.out;
  for (const char* point : {"duration_0.01", "duration_0.02"}) {
    EXPECT_NE(slurp((sweep / "soft" / point / "controller.yaml").string()).find("lKnee: 100"), std::string::npos) << point;
    EXPECT_EQ(slurp((sweep / "joint_pd" / point / "controller.yaml").string()).find("lKnee: 100"), std::string::npos) << point;
  }
  EXPECT_NE(slurp((sweep / "sweep.md").string()).find("| soft | joint_pd | robots/draco2/joint_pd.yaml + controller.kp.lKnee=100 |"),
            std::string::npos);

  const fs::path threshold = kScratch.fresh("label_threshold");
  const Proc t = pushbench("threshold scenarios/draco2_hang.yaml --controller joint_pd@stiff --controller joint_pd@soft "
                           "--set soft:controller.kp.lKnee=100 --along harness.stiffness --max 2000 --tol 1000 "
                           "--set duration=0.01 --out " + threshold.string());
  ASSERT_EQ(t.status, 0) << t.out;
  const std::string md = slurp((threshold / "threshold.md").string());
  EXPECT_NE(md.find("| soft | joint_pd | robots/draco2/joint_pd.yaml + controller.kp.lKnee=100 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| stiff | joint_pd | robots/draco2/joint_pd.yaml |"), std::string::npos) << md;
  EXPECT_NE(slurp((threshold / "soft" / "a2000.0000" / "controller.yaml").string()).find("lKnee: 100"), std::string::npos);
  EXPECT_EQ(slurp((threshold / "stiff" / "a2000.0000" / "controller.yaml").string()).find("lKnee: 100"), std::string::npos);
}
