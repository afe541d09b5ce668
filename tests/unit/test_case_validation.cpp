// Input validation: every mistake in a case file stops the run before any work, with a
// message that names the key, the file and what would be valid.
#include <gtest/gtest.h>

#include <Teuchos_Array.hpp>

#include <filesystem>
#include <fstream>

#include "framework/core/error.hpp"
#include "framework/params/case_file.hpp"
#include "framework/params/declare.hpp"
#include "framework/params/describe.hpp"
#include "framework/params/validate.hpp"
#include "framework/run/case_schema.hpp"
#include "physics/registry.hpp"

namespace ispg {
namespace {

// Validates a case given as YAML text and returns the error message ("" if valid).
std::string problems_of(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    auto input = params::read_case_string(yaml, "test.yaml");
    const auto valid = case_valid_parameters(module_registry());
    params::apply_overrides(input, valid, overrides);
    params::validate_and_fill(input, valid, {"test.yaml", std::filesystem::current_path().string()});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(CaseValidation, MinimalCaseIsValidAndGetsDefaults) {
  auto input = params::read_case_string("case:\n  name: demo\n", "test.yaml");
  params::validate_and_fill(input, case_valid_parameters(module_registry()), {"test.yaml", ""});
  EXPECT_EQ(input.sublist("case").get<std::string>("name"), "demo");
  EXPECT_DOUBLE_EQ(input.sublist("time").get<double>("end_time"), 1.0);
  const auto& dilation = input.sublist("discretization").get<Teuchos::Array<double>>("dilation");
  ASSERT_EQ(dilation.size(), 3);
  EXPECT_DOUBLE_EQ(dilation[0], 1.5);
  EXPECT_EQ(input.sublist("discretization").get<std::string>("kernel"), "cubic_box");
}

TEST(CaseValidation, MisspeltKeyIsNamedWithSuggestionAndValidKeys) {
  const auto msg = problems_of("time:\n  end_tme: 2.0\n");
  EXPECT_TRUE(contains(msg, "test.yaml")) << msg;
  EXPECT_TRUE(contains(msg, "unknown key 'time.end_tme'")) << msg;
  EXPECT_TRUE(contains(msg, "did you mean 'end_time'")) << msg;
  EXPECT_TRUE(contains(msg, "max_steps")) << msg;  // the valid keys are listed
}

TEST(CaseValidation, UnknownSectionIsReported) {
  const auto msg = problems_of("tmie:\n  end_time: 2.0\n");
  EXPECT_TRUE(contains(msg, "unknown key 'tmie'")) << msg;
  EXPECT_TRUE(contains(msg, "did you mean 'time'")) << msg;
}

TEST(CaseValidation, WrongTypeIsReported) {
  const auto msg = problems_of("time:\n  end_time: soon\n");
  EXPECT_TRUE(contains(msg, "'time.end_time' must be a real")) << msg;
  EXPECT_TRUE(contains(msg, "soon")) << msg;
}

TEST(CaseValidation, IntegerLiteralIsAcceptedForReal) {
  EXPECT_EQ(problems_of("time:\n  end_time: 2\n"), "");
}

TEST(CaseValidation, OutOfRangeValueIsReportedWithRange) {
  const auto msg = problems_of("material:\n  density: -1.0\n");
  EXPECT_TRUE(contains(msg, "'material.density'")) << msg;
  EXPECT_TRUE(contains(msg, "out of range")) << msg;
  const auto msg2 = problems_of("discretization:\n  dilation: [1.5, 0.5, 1.5]\n");
  EXPECT_TRUE(contains(msg2, "'discretization.dilation'")) << msg2;
  EXPECT_TRUE(contains(msg2, "in [1, 6]")) << msg2;
}

TEST(CaseValidation, BadChoiceListsTheChoices) {
  const auto msg = problems_of("discretization:\n  kernel: cubic_bx\n");
  EXPECT_TRUE(contains(msg, "'discretization.kernel' = 'cubic_bx' is not valid")) << msg;
  EXPECT_TRUE(contains(msg, "cubic_sphere")) << msg;
  EXPECT_TRUE(contains(msg, "did you mean 'cubic_box'")) << msg;
}

TEST(CaseValidation, ArrayOfWrongLengthIsReported) {
  const auto msg = problems_of("discretization:\n  dilation: [1.5, 1.5]\n");
  EXPECT_TRUE(contains(msg, "must have 3 entries, got 2")) << msg;
}

TEST(CaseValidation, SingleNumberFillsAFixedSizeArray) {
  auto input = params::read_case_string("discretization:\n  dilation: 1.7\n", "test.yaml");
  params::validate_and_fill(input, case_valid_parameters(module_registry()), {"test.yaml", ""});
  const auto& d = input.sublist("discretization").get<Teuchos::Array<double>>("dilation");
  ASSERT_EQ(d.size(), 3);
  EXPECT_DOUBLE_EQ(d[2], 1.7);
}

TEST(CaseValidation, AllProblemsAreReportedTogether) {
  const auto msg = problems_of("time:\n  end_tme: 1\nmaterial:\n  density: 0\n");
  EXPECT_TRUE(contains(msg, "2 problems")) << msg;
}

TEST(CaseValidation, NamedBlocksAreValidatedAgainstTheTemplate) {
  const auto msg = problems_of("scene:\n  blocks:\n    cube:\n      shape: cube\n      spcing: 0.1\n");
  EXPECT_TRUE(contains(msg, "'scene.blocks.cube.shape' = 'cube' is not valid")) << msg;
  EXPECT_TRUE(contains(msg, "unknown key 'scene.blocks.cube.spcing'")) << msg;
}

TEST(CaseValidation, UnknownModuleIsReportedWithTheBuiltModules) {
  const auto msg = problems_of("modules:\n  no_such_module: {}\n");
  EXPECT_TRUE(contains(msg, "unknown key 'modules.no_such_module'")) << msg;
}

TEST(CaseValidation, SolverSectionsAreValidated) {
  const auto msg = problems_of("solvers:\n  pressure:\n    solver: cgg\n");
  EXPECT_FALSE(msg.empty());
  EXPECT_TRUE(contains(msg, "solvers.pressure.solver")) << msg;
  EXPECT_TRUE(contains(msg, "gmres")) << msg;
}

TEST(CaseValidation, YamlSyntaxErrorNamesFileAndLine) {
  try {
    params::read_case_string("time:\n  end_time: [1.0\n", "broken.yaml");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_TRUE(contains(msg, "broken.yaml")) << msg;
    EXPECT_TRUE(contains(msg, "not valid YAML")) << msg;
  }
}

TEST(CaseValidation, MissingCaseFileIsReported) {
  try {
    params::read_case_file("/nonexistent/case.yaml");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.what(), "/nonexistent/case.yaml"));
  }
}

TEST(CaseValidation, MissingReferencedFileIsReported) {
  Teuchos::ParameterList valid("case");
  params::add_file(valid, "geometry", "", "A geometry file");
  auto input = params::read_case_string("geometry: no_such_mesh.msh\n", "test.yaml");
  try {
    params::validate_and_fill(input, valid, {"test.yaml", "/tmp"});
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_TRUE(contains(msg, "'geometry': file 'no_such_mesh.msh' does not exist")) << msg;
    EXPECT_TRUE(contains(msg, "/tmp/no_such_mesh.msh")) << msg;
  }
}

TEST(CaseValidation, OverridesAreTypedByTheDeclaration) {
  EXPECT_EQ(problems_of("case:\n  name: x\n", {"time.end_time=0.25", "time.max_steps=3",
                                                "discretization.dilation=[1.6,1.6,1.7]"}), "");
  EXPECT_EQ(problems_of("", {"discretization.dilation=1.6"}), "");  // one value for every axis
  const auto msg = problems_of("", {"time.end_time=soon"});
  EXPECT_TRUE(contains(msg, "'soon' is not a real number")) << msg;
  const auto msg2 = problems_of("", {"time.end_tim=1"});
  EXPECT_TRUE(contains(msg2, "unknown key 'end_tim'")) << msg2;
  const auto msg3 = problems_of("", {"time.max_steps=1.5"});
  EXPECT_TRUE(contains(msg3, "not an integer")) << msg3;
}

TEST(CaseValidation, OverrideValueReachesTheCase) {
  auto input = params::read_case_string("time:\n  end_time: 1.0\n", "test.yaml");
  const auto valid = case_valid_parameters(module_registry());
  params::apply_overrides(input, valid, {"time.end_time=0.25"});
  params::validate_and_fill(input, valid, {"test.yaml", ""});
  EXPECT_DOUBLE_EQ(input.sublist("time").get<double>("end_time"), 0.25);
}

TEST(CaseValidation, DescribeListsEveryFrameworkSection) {
  std::ostringstream out;
  params::describe(out, case_valid_parameters(module_registry()));
  const auto text = out.str();
  for (const char* key : {"end_time:", "dilation:", "kernel:", "density:", "blocks:", "solvers:", "modules:"})
    EXPECT_TRUE(contains(text, key)) << key;
  EXPECT_TRUE(contains(text, "one of: cubic_box")) << text;
}

}  // namespace
}  // namespace ispg
