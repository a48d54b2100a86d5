// Problem files: exact round trip, error messages, and replay of every
// recorded problem in test/qp/data/*.qp (dropped there from WBLC runs).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "kkt.hpp"
#include "pushbench/qp/goldfarb_idnani.hpp"
#include "pushbench/qp/nlopt_slsqp.hpp"
#include "random_qp.hpp"

#ifndef PB_QP_DATA_DIR
#error "PB_QP_DATA_DIR must name test/qp/data"
#endif

namespace pb::qp {
namespace {

namespace fs = std::filesystem;

TEST(QpIo, RoundTripIsExact) {
  const Problem p = testing::draco2Like(4);
  const fs::path path = fs::temp_directory_path() / "pb_qp_roundtrip.qp";
  saveProblem(path.string(), p);
  const Problem q = loadProblem(path.string());
  fs::remove(path);
  EXPECT_EQ(q.H, p.H);
  EXPECT_EQ(q.c, p.c);
  EXPECT_EQ(q.A_eq, p.A_eq);
  EXPECT_EQ(q.b_eq, p.b_eq);
  EXPECT_EQ(q.A_in, p.A_in);
  EXPECT_EQ(q.b_in, p.b_in);
}

TEST(QpIo, ParsesCommentsAndEmptySections) {
  std::istringstream in(
      "# a comment\npushbench_qp 1\nn 2 m_eq 0 m_in 1  # sizes\n"
      "H\n2 0\n0 2\nc\n-2 -5\nA_eq\nb_eq\nA_in\n1 -2\nb_in\n-2\nend\n");
  const Problem p = readProblem(in, "inline");
  EXPECT_EQ(p.n(), 2);
  EXPECT_EQ(p.A_eq.rows(), 0);
  EXPECT_EQ(p.A_in(0, 1), -2.0);
  EXPECT_EQ(p.b_in[0], -2.0);
}

std::string errorOf(const std::string& text) {
  std::istringstream in(text);
  try {
    readProblem(in, "bad.qp");
  } catch (const QpError& e) {
    return e.what();
  }
  return "no error";
}

TEST(QpIo, ErrorsNameFileAndPlace) {
  const std::string head = "pushbench_qp 1\nn 1 m_eq 0 m_in 0\n";
  EXPECT_EQ(errorOf("qp 1\n"), "bad.qp: line 1: expected 'pushbench_qp', found 'qp'");
  EXPECT_EQ(errorOf("pushbench_qp 2\n"), "bad.qp: line 1: unsupported format version (expected 1)");
  EXPECT_EQ(errorOf(head + "H\nx\n"), "bad.qp: line 4: 'x' is not a number (in H)");
  EXPECT_EQ(errorOf(head + "H\n1\nc\n"), "bad.qp: end of input: too few numbers in c");
  EXPECT_EQ(errorOf("pushbench_qp 1\nn -3"), "bad.qp: line 2: bad n '-3'");
  EXPECT_EQ(errorOf(head + "H 1 c 0 A_eq b_eq A_in b_in end extra"),
            "bad.qp: line 3: unexpected text after 'end'");
  EXPECT_THROW(loadProblem("/nonexistent/dir/x.qp"), QpError);
  for (const std::string& m : {errorOf("qp"), errorOf(head + "H\n")})
    EXPECT_EQ(std::count(m.begin(), m.end(), '\n'), 0) << m;
}

TEST(QpIo, RecordedProblems) {
  // Every *.qp here must be solved by Goldfarb-Idnani with KKT residuals
  // below 1e-8 and agree with SLSQP to 1e-6 (the random-problem tolerances).
  std::vector<fs::path> files;
  if (fs::is_directory(PB_QP_DATA_DIR))
    for (const auto& e : fs::directory_iterator(PB_QP_DATA_DIR))
      if (e.path().extension() == ".qp") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) GTEST_SKIP() << "no recorded problems in " << PB_QP_DATA_DIR;
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    const Problem p = loadProblem(f.string());
    GoldfarbIdnaniSolver gi;
    NloptSlsqpSolver sq;
    Result a, b;
    ASSERT_EQ(gi.solve(p, a), Status::Optimal);
    EXPECT_LT(testing::kkt(p, a).worst(), 1e-8);
    ASSERT_EQ(sq.solve(p, b), Status::Optimal);
    EXPECT_LT((a.x - b.x).lpNorm<Eigen::Infinity>() / (1.0 + b.x.lpNorm<Eigen::Infinity>()), 1e-6);
  }
}

}  // namespace
}  // namespace pb::qp
