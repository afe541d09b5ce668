// Validation of a linear solver's parameter list: every mistake is an ispg::Error that names
// the solver, the key or value, and what would be valid.
#include <gtest/gtest.h>

#include <string>

#include "framework/core/error.hpp"
#include "framework/linalg/linear_solver.hpp"
#include "framework/linalg/solver_parameters.hpp"

namespace {

using ispg::LinearSolver;

/// The message of the ispg::Error thrown when constructing a solver from `p`, or "" if none.
std::string construction_error(const Teuchos::ParameterList& p) {
  try {
    LinearSolver solver("pressure", p);
  } catch (const ispg::Error& e) {
    return e.what();
  }
  return {};
}

void expect_contains(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << "message: " << message << "\nmissing: " << part;
}

TEST(SolverParameters, MisspeltKeyNamesTheKeySuggestsTheFixAndListsTheValidKeys) {
  Teuchos::ParameterList p;
  p.set("tolerence", 1e-6);
  const std::string m = construction_error(p);
  ASSERT_FALSE(m.empty()) << "a misspelt key must throw";
  expect_contains(m, "linear solver 'pressure'");
  expect_contains(m, "'tolerence'");
  expect_contains(m, "did you mean 'tolerance'");
  for (const char* key : {"solver", "preconditioner", "tolerance", "max_iterations", "restart",
                          "reuse_preconditioner", "throw_on_failure", "verbosity", "muelu", "ifpack2"})
    expect_contains(m, key);
}

TEST(SolverParameters, WrongTypeNamesTheKeyTheExpectedTypeAndTheValueGiven) {
  Teuchos::ParameterList p;
  p.set("tolerance", std::string("small"));
  const std::string m = construction_error(p);
  ASSERT_FALSE(m.empty()) << "a string tolerance must throw";
  expect_contains(m, "'tolerance'");
  expect_contains(m, "a real number");
  expect_contains(m, "\"small\"");

  Teuchos::ParameterList q;
  q.set("max_iterations", 10.5);
  const std::string mq = construction_error(q);
  expect_contains(mq, "'max_iterations'");
  expect_contains(mq, "an integer");
}

TEST(SolverParameters, UnknownSolverNameListsTheValidChoices) {
  Teuchos::ParameterList p;
  p.set("solver", std::string("cgs"));
  const std::string m = construction_error(p);
  ASSERT_FALSE(m.empty()) << "an unknown solver must throw";
  expect_contains(m, "'solver'");
  expect_contains(m, "\"cgs\"");
  expect_contains(m, "valid choices: cg, gmres, bicgstab");

  Teuchos::ParameterList q;
  q.set("preconditioner", std::string("amg"));
  const std::string mq = construction_error(q);
  expect_contains(mq, "'preconditioner'");
  expect_contains(mq, "muelu, ifpack2_ilut, ifpack2_relaxation, none");
}

TEST(SolverParameters, OutOfRangeNumberNamesTheRange) {
  Teuchos::ParameterList p;
  p.set("tolerance", -1.0);
  const std::string m = construction_error(p);
  expect_contains(m, "'tolerance'");
  expect_contains(m, "between");
}

TEST(SolverParameters, MisspeltMueLuParameterIsCaughtWhenTheSolverIsCreated) {
  Teuchos::ParameterList p;
  p.sublist("muelu").set("coarse: typ", std::string("RELAXATION"));
  const std::string m = construction_error(p);
  ASSERT_FALSE(m.empty());
  expect_contains(m, "\"coarse: typ\"");
  expect_contains(m, "did you mean \"coarse: type\"");

  Teuchos::ParameterList q;
  q.sublist("muelu").set("problem", std::string("Poisson-3D"));  // MueLu spells it "problem: type"
  expect_contains(construction_error(q), "\"problem\"");
}

TEST(SolverParameters, MisspeltIfpack2ParameterIsCaughtWhenTheSolverIsCreated) {
  Teuchos::ParameterList p;
  p.set("preconditioner", std::string("ifpack2_ilut"));
  p.sublist("ifpack2").set("fact: ilut level-of-fil", 2.0);
  const std::string m = construction_error(p);
  expect_contains(m, "\"fact: ilut level-of-fil\"");
  expect_contains(m, "did you mean \"fact: ilut level-of-fill\"");

  Teuchos::ParameterList q;
  q.set("preconditioner", std::string("ifpack2_relaxation"));
  q.sublist("ifpack2").set("relaxation: sweep", 2);
  const std::string mq = construction_error(q);
  expect_contains(mq, "ifpack2_relaxation");
  expect_contains(mq, "relaxation: sweep");
}

TEST(SolverParameters, EmptyListGivesTheDocumentedDefaults) {
  const LinearSolver solver("pressure", Teuchos::ParameterList());
  const ispg::LinearSolverSettings& s = solver.settings();
  EXPECT_EQ(s.solver, "cg");
  EXPECT_EQ(s.preconditioner, "muelu");
  EXPECT_DOUBLE_EQ(s.tolerance, 1e-8);
  EXPECT_TRUE(s.reuse_preconditioner);
  EXPECT_FALSE(s.throw_on_failure);
}

TEST(SolverParameters, IntegerIsAcceptedWhereARealNumberIsExpected) {
  Teuchos::ParameterList p;
  p.set("tolerance", 1);  // YAML "tolerance: 1" arrives as an int
  const LinearSolver solver("pressure", p);
  EXPECT_DOUBLE_EQ(solver.settings().tolerance, 1.0);
}

TEST(SolverParameters, EveryKeyHasDocumentationAndADefault) {
  const Teuchos::ParameterList valid = LinearSolver::valid_parameters();
  int keys = 0;
  for (auto it = valid.begin(); it != valid.end(); ++it, ++keys) {
    const Teuchos::ParameterEntry& e = valid.entry(it);
    EXPECT_FALSE(e.docString().empty()) << valid.name(it);
  }
  EXPECT_EQ(keys, 10);
  EXPECT_EQ(ispg::linear_solver_choices("solver"), (std::vector<std::string>{"cg", "gmres", "bicgstab"}));
}

TEST(SolverParameters, SublistsArePassedThrough) {
  Teuchos::ParameterList p;
  p.set("preconditioner", std::string("ifpack2_relaxation"));
  p.sublist("ifpack2").set("relaxation: type", std::string("Jacobi"));
  p.sublist("muelu").set("coarse: max size", 500);
  const LinearSolver solver("pressure", p);
  EXPECT_EQ(solver.settings().ifpack2.get<std::string>("relaxation: type"), "Jacobi");
  EXPECT_EQ(solver.settings().muelu.get<int>("coarse: max size"), 500);
}

}  // namespace
