// Tests of the MPSAT reader, writer and validator (shared spec mpsat.md,
// paper Section 4.1): every rule and every syntax error is rejected with a
// message naming the rule and the line or clauses; valid files round-trip.
#include <catch2/catch.hpp>

#include <crp/mpsat.hpp>

#include <string>

using crp::InputError;
using crp::mpsat::parse;
using Catch::Matchers::Contains;

namespace {
// The message of the InputError thrown by parse(text), or "" if none.
std::string error_of(const std::string& text) {
  try {
    parse(text, "t.cnf");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("parse: the paper's Fig. 4 formula", "[mpsat][parse]") {
  const auto f = parse("c paper Fig. 4\np cnf 5 5\n1 2 0\n1 3 4 0\n1 4 5 0\n-1 -2 -3 0\n-3 -4 -5 0\n");
  CHECK(f.num_vars == 5);
  REQUIRE(f.clauses.size() == 5);
  CHECK(f.clauses[1] == std::vector<int>{1, 3, 4});
  CHECK(f.clauses[4] == std::vector<int>{-3, -4, -5});
  CHECK(f.order.empty());  // no order line: identity
  REQUIRE(f.comments.size() == 1);
  CHECK(f.comments[0] == "paper Fig. 4");
}

TEST_CASE("parse: clauses spanning lines, CRLF, order line anywhere", "[mpsat][parse]") {
  const auto f = parse("p cnf 3 2\r\n1 2\r\n 0 -3\r\nc mpsat-order 3 1 2\r\n0\r\n");
  REQUIRE(f.clauses.size() == 2);
  CHECK(f.clauses[0] == std::vector<int>{1, 2});
  CHECK(f.clauses[1] == std::vector<int>{-3});
  CHECK(f.order == std::vector<int>{3, 1, 2});
  // Order line before the p line is accepted too.
  CHECK(parse("c mpsat-order 2 1\np cnf 2 1\n1 2 0\n").order == std::vector<int>{2, 1});
}

TEST_CASE("parse: rule 1, clause sizes 0 and 4+", "[mpsat][parse][invalid]") {
  auto e = error_of("p cnf 4 2\n1 2 0\n0\n");
  CHECK_THAT(e, Contains("rule 1") && Contains("clause 2 (line 3)") && Contains("0 literals"));
  e = error_of("p cnf 5 1\n1 2 3 4 0\n");
  CHECK_THAT(e, Contains("rule 1") && Contains("clause 1 (line 2)") && Contains("4 literals"));
  e = error_of("p cnf 5 1\n-1 -2 -3 -4 -5 0\n");
  CHECK_THAT(e, Contains("rule 1") && Contains("5 literals"));
}

TEST_CASE("parse: rule 1, repeated and out-of-range variables", "[mpsat][parse][invalid]") {
  auto e = error_of("p cnf 3 2\n1 2 0\n3 1 3 0\n");
  CHECK_THAT(e, Contains("rule 1") && Contains("repeats variable 3") && Contains("clause 2 (line 3)"));
  e = error_of("p cnf 3 1\n-2 -2 0\n");
  CHECK_THAT(e, Contains("repeats variable 2"));
  // x and not x in one clause: a repeated variable (reported before rule 2).
  e = error_of("p cnf 3 1\n2 -2 0\n");
  CHECK_THAT(e, Contains("rule 1") && Contains("repeats variable 2"));
  e = error_of("p cnf 3 1\n1 4 0\n");
  CHECK_THAT(e, Contains("rule 1") && Contains("variable 4") && Contains("N = 3") && Contains("line 2"));
  e = error_of("p cnf 3 2\n1 0\n\n-7 -1 0\n");
  CHECK_THAT(e, Contains("rule 1") && Contains("variable 7") && Contains("clause 2 (line 4)"));
}

TEST_CASE("parse: rule 2, mixed clauses", "[mpsat][parse][invalid]") {
  const auto e = error_of("p cnf 3 3\n1 2 0\n-1 -2 0\n1 -3 0\n");
  CHECK_THAT(e, Contains("rule 2") && Contains("monotone") && Contains("clause 3 (line 4)") && Contains("1 -3 0"));
}

TEST_CASE("parse: rule 3, wrong p count", "[mpsat][parse][invalid]") {
  auto e = error_of("c x\np cnf 3 3\n1 2 0\n-2 -3 0\n");
  CHECK_THAT(e, Contains("rule 3") && Contains("t.cnf:2:") && Contains("declares 3") && Contains("has 2"));
  e = error_of("p cnf 3 1\n1 2 0\n-2 -3 0\n");
  CHECK_THAT(e, Contains("rule 3") && Contains("declares 1") && Contains("has 2"));
}

TEST_CASE("parse: rule 4, crossing clauses", "[mpsat][parse][invalid]") {
  auto e = error_of("p cnf 4 2\n1 3 0\n2 4 0\n");
  CHECK_THAT(e, Contains("rule 4") && Contains("positive") && Contains("clause 1 (line 2)") && Contains("clause 2 (line 3)"));
  // A middle leg inside the other's span crosses too.
  e = error_of("p cnf 5 3\n-1 -2 0\n-1 -3 -5 0\n-2 -4 0\n");
  CHECK_THAT(e, Contains("rule 4") && Contains("negative") && Contains("clause 2") && Contains("clause 3"));
  // Identical 3-clauses cross (the middle leg of one cuts the other's bar).
  e = error_of("p cnf 3 2\n1 2 3 0\n1 2 3 0\n");
  CHECK_THAT(e, Contains("rule 4"));
  // The same clauses are fine on opposite sides, and after reordering
  // the variables the crossing pair no longer crosses.
  CHECK(error_of("p cnf 4 2\n1 3 0\n-2 -4 0\n").empty());
  CHECK(error_of("c mpsat-order 1 3 2 4\np cnf 4 2\n1 3 0\n2 4 0\n").empty());
  // And a valid order can make a formula cross.
  e = error_of("c mpsat-order 1 2 3 4\np cnf 4 2\n1 3 0\n2 4 0\n");
  CHECK_THAT(e, Contains("rule 4"));
}

TEST_CASE("parse: malformed order lines", "[mpsat][parse][invalid]") {
  auto e = error_of("p cnf 3 1\nc mpsat-order 1 2\n1 0\n");
  CHECK_THAT(e, Contains("malformed order line") && Contains("t.cnf:2:") && Contains("lists 2"));
  e = error_of("p cnf 3 1\nc mpsat-order 1 2 2\n1 0\n");
  CHECK_THAT(e, Contains("malformed order") && Contains("listed twice") && Contains(":2:"));
  e = error_of("p cnf 3 1\nc mpsat-order 1 2 4\n1 0\n");
  CHECK_THAT(e, Contains("malformed order") && Contains("outside 1..3"));
  e = error_of("p cnf 3 1\nc mpsat-order 1 two 3\n1 0\n");
  CHECK_THAT(e, Contains("malformed order line") && Contains("'two'"));
  e = error_of("p cnf 2 1\nc mpsat-order 1 2\nc mpsat-order 2 1\n1 0\n");
  CHECK_THAT(e, Contains("second order line") && Contains(":3:"));
}

TEST_CASE("parse: garbage, empty files and bad p lines", "[mpsat][parse][invalid]") {
  CHECK_THAT(error_of(""), Contains("empty file"));
  CHECK_THAT(error_of("  \n\n\t\n"), Contains("empty file"));
  CHECK_THAT(error_of("c only a comment\n"), Contains("no 'p cnf N M' line"));
  CHECK_THAT(error_of("p cnf 3 1\n1 x 0\n"), Contains("t.cnf:2:") && Contains("garbage token 'x'"));
  CHECK_THAT(error_of("p cnf 3 1\n1 2.5 0\n"), Contains("garbage token '2.5'"));
  CHECK_THAT(error_of("p cnf 3 1\n1 99999999999999999999 0\n"), Contains("garbage token"));
  CHECK_THAT(error_of("p cnf 3 1\n%\n0\n"), Contains("garbage token '%'"));
  CHECK_THAT(error_of("1 2 0\np cnf 2 1\n"), Contains("before the 'p cnf N M' line") && Contains(":1:"));
  CHECK_THAT(error_of("p cnf 3\n1 0\n"), Contains("expected 'p cnf <variables> <clauses>'"));
  CHECK_THAT(error_of("p dnf 3 1\n1 0\n"), Contains("expected 'p cnf"));
  CHECK_THAT(error_of("p cnf -3 1\n1 0\n"), Contains("non-negative"));
  CHECK_THAT(error_of("p cnf 3 1\np cnf 3 1\n1 0\n"), Contains("second p line") && Contains(":2:"));
  CHECK_THAT(error_of("p cnf 999999999 0\n"), Contains("at most"));
  CHECK_THAT(error_of("p cnf 3 1\n1 2\n"), Contains("not terminated by 0") && Contains(":2:"));
  CHECK_THAT(error_of("p cnf 3 1\ncomment without space\n1 0\n"), Contains("garbage token 'comment'"));
}

TEST_CASE("to_dimacs round-trips and always writes the order line", "[mpsat][parse]") {
  crp::mpsat::Formula f;
  f.num_vars = 4;
  f.clauses = {{1, 3}, {-4, -2}, {2}};
  f.comments = {"hello", ""};
  const std::string text = crp::mpsat::to_dimacs(f);
  CHECK_THAT(text, Contains("c mpsat-order 1 2 3 4\n") && Contains("p cnf 4 3\n") && Contains("-4 -2 0\n"));
  const auto g = parse(text);
  CHECK(g.num_vars == 4);
  CHECK(g.clauses == f.clauses);
  CHECK(g.order == std::vector<int>{1, 2, 3, 4});
  CHECK(g.comments == f.comments);
  f.order = {2, 4, 1, 3};
  CHECK(parse(crp::mpsat::to_dimacs(f)).order == f.order);
}

TEST_CASE("validate: formulas built in code", "[mpsat][parse]") {
  crp::mpsat::Formula f;
  f.num_vars = 4;
  f.clauses = {{1, 3}, {2, 4}};
  CHECK_THROWS_WITH(crp::mpsat::validate(f), Contains("rule 4") && Contains("clause 1") && Contains("clause 2"));
  f.order = {1, 3, 2, 4};
  CHECK_NOTHROW(crp::mpsat::validate(f));
  f.order = {1, 3, 2};
  CHECK_THROWS_WITH(crp::mpsat::validate(f), Contains("malformed order"));
  f.order.clear();
  f.clauses = {{1, -2}};
  CHECK_THROWS_WITH(crp::mpsat::validate(f), Contains("rule 2"));
}

TEST_CASE("read_file: a missing file is an input error", "[mpsat][parse]") {
  CHECK_THROWS_AS(crp::mpsat::read_file(std::string(CRP_TEST_TMP) + "/does-not-exist.cnf"), InputError);
}
