// Every example the command line shows (each command's `--help` footer) and
// every example in docs/cli.md runs and exits 0, with short durations via
// --set so the suite stays fast; every option a command's help lists is
// described in that command's section of docs/cli.md.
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
const std::vector<std::string> kCommands = {"run",       "compare", "sweep",  "list", "model inspect",
                                            "threshold", "view",    "export", "bound"};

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

// A short version of an example: runs end after a few ticks, outputs go to a
// temporary folder; a run folder named `runs/...` (view, export) is the one
// made by makeExampleRun in that folder.
std::string shortened(std::string example, int i) {
  const std::string cmd = example.substr(0, example.find(' '));
  const fs::path out = kScratch.root() / std::to_string(i);
  if (cmd == "run" || cmd == "compare" || cmd == "sweep" || cmd == "threshold")
    return example + " --set duration=0.02 --out " + out.string() + (cmd == "run" ? " --quiet" : "");
  if (cmd != "view" && cmd != "export") return example;
  for (std::size_t p = 0; (p = example.find(" runs/", p)) != std::string::npos; p += 6)
    example.replace(p + 1, 5, (kScratch.root() / "runs").string() + "/");
  return example + " --out " + out.string() + (cmd == "view" ? ".html" : ".csv");
}

// The run folder the view and export examples name, 2.5 s long (export's example reads 1-2 s).
void makeExampleRun() {
  const fs::path dir = kScratch.root() / "runs" / "draco2_hang-joint_pd";
  const Proc p = pushbench("run scenarios/draco2_hang.yaml --controller joint_pd --set duration=2.5 --quiet --out " +
                           dir.string());
  ASSERT_EQ(p.status, 0) << p.out;
}

}  // namespace

TEST(CliExamples, HelpAndDocExamplesRun) {
  std::vector<std::string> examples;
  for (const auto& c : kCommands) {
    const Proc h = pushbench(c + " --help");
    ASSERT_EQ(h.status, 0) << c << "\n" << h.out;
    const auto ex = helpExamples(h.out);
    EXPECT_FALSE(ex.empty()) << c << " --help shows no example";
    examples.insert(examples.end(), ex.begin(), ex.end());
  }
  const auto doc = docExamples(slurp(kSrc + "/docs/cli.md"));
  EXPECT_GE(doc.size(), kCommands.size());
  examples.insert(examples.end(), doc.begin(), doc.end());
  makeExampleRun();
  for (std::size_t i = 0; i < examples.size(); ++i) {
    const std::string args = shortened(examples[i], static_cast<int>(i));
    const Proc p = pushbench(args);
    // A build without node has no viewer page; `view` says so (docs/cli.md "view").
    if (args.rfind("view ", 0) == 0 && p.out.find("the viewer page was not built") != std::string::npos) continue;
    EXPECT_EQ(p.status, 0) << "pushbench " << args << "\n" << p.out;
  }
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
  for (const auto& c : kCommands) {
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
