// Tests of the NMPC problem records (teleop/nmpc_io.h).
#include "teleop/nmpc_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "common/errors.h"
#include "tests/teleop/nmpc_test_util.h"

namespace teleopsim::teleop {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using testing_problems::Cornering;
namespace vs = vehicle;

TEST(NmpcProblemJson, RoundTripsExactly) {
  NmpcProblem p = Cornering();
  p.x0[vs::kFyF] = 1234.5678901234567;
  const NmpcProblem q = NmpcProblemFromJsonLine(ToJsonLine(p));
  for (int i = 0; i < vs::kSt9Size; ++i) EXPECT_EQ(p.x0[i], q.x0[i]);
  EXPECT_EQ(p.target_V.x, q.target_V.x);
  EXPECT_EQ(p.target_V.yaw, q.target_V.yaw);
  EXPECT_EQ(p.v_ref_mps, q.v_ref_mps);
  EXPECT_EQ(p.mu_cons, q.mu_cons);
}

TEST(NmpcProblemJson, BadLinesNameTheField) {
  EXPECT_THAT(
      [] {
        NmpcProblemFromJsonLine(R"({"x0":[1,2],"target":[1,2,3],"v_ref":1,"mu_cons":0.9})", "p.jsonl", 3);
      },
      ThrowsMessage<InputError>(HasSubstr("p.jsonl: line 3: x0")));
  EXPECT_THAT(
      [] {
        NmpcProblemFromJsonLine(R"({"x0":[0,0,0,0,0,0,0,0,5],"target":[1,2,3],"v_ref":1,"mu_cons":0})",
                                "p.jsonl", 4);
      },
      ThrowsMessage<InputError>(HasSubstr("line 4: mu_cons")));
  EXPECT_THAT([] { NmpcProblemFromJsonLine("{not json", "p.jsonl", 5); },
              ThrowsMessage<InputError>(HasSubstr("line 5")));
}

// The "reset" mark (the solve after a warm-start reset starts cold) round-trips, is written
// only when set (older files read as before), and must be a boolean.
TEST(NmpcProblemJson, ResetMarkRoundTripsAndIsOptional) {
  const NmpcProblem p = Cornering();
  EXPECT_EQ(ToJsonLine(p).find("reset"), std::string::npos);
  EXPECT_FALSE(NmpcRecordFromJsonLine(ToJsonLine(p)).reset_before);
  const NmpcRecord r = NmpcRecordFromJsonLine(ToJsonLine(p, /*reset_before=*/true));
  EXPECT_TRUE(r.reset_before);
  EXPECT_EQ(r.problem.v_ref_mps, p.v_ref_mps);
  EXPECT_THAT(
      [] {
        NmpcRecordFromJsonLine(
            R"({"x0":[0,0,0,0,0,0,0,0,5],"target":[1,2,3],"v_ref":1,"mu_cons":0.9,"reset":1})", "p.jsonl", 7);
      },
      ThrowsMessage<InputError>(HasSubstr("line 7: reset")));
}

// A file of two records with a blank line between them: both read, in order; an error names
// the file and the line number counted with the blank line.
TEST(NmpcProblemJson, ReadsFilesAndNamesTheLine) {
  const std::string path = ::testing::TempDir() + "nmpc_io_test.jsonl";
  NmpcProblem a = Cornering(), b = Cornering();
  b.v_ref_mps = 3.25;
  {
    std::ofstream out(path);
    out << ToJsonLine(a) << "\n\n" << ToJsonLine(b) << "\n";
  }
  const std::vector<NmpcProblem> read = ReadNmpcProblems(path);
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0].v_ref_mps, a.v_ref_mps);
  EXPECT_EQ(read[1].v_ref_mps, 3.25);
  {
    std::ofstream out(path, std::ios::app);
    out << R"({"x0":[0,0,0,0,0,0,0,0,5],"target":[1,2,3],"v_ref":-1,"mu_cons":0.9})"
        << "\n";
  }
  EXPECT_THAT([&] { ReadNmpcProblems(path); }, ThrowsMessage<InputError>(HasSubstr("line 4: v_ref")));
  std::remove(path.c_str());
  EXPECT_THAT([&] { ReadNmpcProblems(path); }, ThrowsMessage<InputError>(HasSubstr("cannot open")));
}

}  // namespace
}  // namespace teleopsim::teleop
