#include "framework/linalg/preconditioner.hpp"

#include <Ifpack2_Factory.hpp>
#include <Ifpack2_Relaxation.hpp>
#include <MueLu_CreateTpetraPreconditioner.hpp>
#include <MueLu_MasterList.hpp>
#include <MueLu_TpetraOperator.hpp>

#include <algorithm>
#include <regex>
#include <sstream>
#include <utility>

#include "framework/core/error.hpp"

namespace ispg::linalg_detail {

namespace {

using TpetraRowMatrix = Tpetra::RowMatrix<>;
using Ifpack2Preconditioner = Ifpack2::Preconditioner<>;
using MueLuOperator = MueLu::TpetraOperator<>;

template <class T>
void set_if_absent(Teuchos::ParameterList& list, const std::string& key, const T& value) {
  if (!list.isParameter(key)) list.set(key, value);
}

std::string ifpack2_type(const std::string& preconditioner) {
  return preconditioner == "ifpack2_ilut" ? "ILUT" : "RELAXATION";
}

/// Teuchos' exception text without its bookkeeping lines ("Throw number = 3", blank runs).
std::string clean_teuchos_message(const std::string& what) {
  std::istringstream in(what);
  std::string line, out;
  bool blank = false;
  while (std::getline(in, line)) {
    if (line.rfind("Throw number", 0) == 0 || line.rfind("Throw test that evaluated", 0) == 0) continue;
    const bool is_blank = line.find_first_not_of(" \t") == std::string::npos;
    if (is_blank && (blank || out.empty())) continue;
    blank = is_blank;
    out += line + "\n";
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

/// Throws for the first key of `list` not in `known` (keys starting with one of
/// `open_prefixes` are forwarded elsewhere and not checked).
void check_names(const std::string& where, const std::string& what, const Teuchos::ParameterList& list,
                 const std::vector<std::string>& known, const std::vector<std::string>& open_prefixes = {}) {
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string& key = list.name(it);
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    if (std::any_of(open_prefixes.begin(), open_prefixes.end(),
                    [&](const std::string& prefix) { return key.rfind(prefix, 0) == 0; }))
      continue;
    const std::string guess = closest_name(key, known);
    std::string valid;
    for (const auto& k : known) valid += (valid.empty() ? "" : ", ") + ("\"" + k + "\"");
    for (const auto& prefix : open_prefixes) valid += ", \"" + prefix + "...\"";
    throw Error(where + ": preconditioner " + what + ": unknown key \"" + key + "\" in the ifpack2 sublist" +
                (guess.empty() ? "" : " (did you mean \"" + guess + "\"?)") + "; valid keys: " + valid);
  }
}

std::vector<std::string> names_of(const Teuchos::ParameterList& list) {
  std::vector<std::string> names;
  for (auto it = list.begin(); it != list.end(); ++it) names.push_back(list.name(it));
  return names;
}

void check_muelu_names(const std::string& where, const Teuchos::ParameterList& list) {
  const Teuchos::ParameterList& master = *MueLu::MasterList::List();
  static const std::regex level_list("level [0-9]+");
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string& key = list.name(it);
    if (key == "user data") continue;
    if (list.isSublist(key) && std::regex_match(key, level_list)) {
      check_muelu_names(where, list.sublist(key));
      continue;
    }
    if (master.isParameter(key)) continue;
    const std::string guess = closest_name(key, names_of(master));
    throw Error(where + ": MueLu has no parameter \"" + key + "\" (muelu sublist)" +
                (guess.empty() ? "" : "; did you mean \"" + guess + "\"?") +
                ". MueLu's names carry a prefix, e.g. \"problem: type\", \"coarse: type\", \"smoother: type\", "
                "\"reuse: type\"; see MueLu's users guide (MasterList)");
  }
  // Types and values of the top-level entries, as MueLu itself validates them (depth 0).
  try {
    Teuchos::ParameterList copy = list;
    copy.remove("user data", false);
    for (auto it = list.begin(); it != list.end(); ++it)
      if (std::regex_match(list.name(it), level_list)) copy.remove(list.name(it));
    copy.validateParameters(master, 0);
  } catch (const std::exception& e) {
    throw Error(where + ": MueLu rejected the muelu sublist: " + clean_teuchos_message(e.what()));
  }
}

}  // namespace

void check_preconditioner_parameters(const std::string& where, const LinearSolverSettings& settings) {
  if (settings.preconditioner == "muelu") {
    check_muelu_names(where, settings.muelu);
  } else if (settings.preconditioner == "ifpack2_ilut") {
    // Ifpack2::ILUT reads its five "fact:" names and ignores any other, so a misspelt key would
    // silently fall back to a default; "trisolver: ..." keys go to its triangular solvers.
    check_names(where, "ifpack2_ilut", settings.ifpack2,
                {"fact: ilut level-of-fill", "fact: absolute threshold", "fact: relative threshold",
                 "fact: relax value", "fact: drop tolerance"},
                {"trisolver: "});
  } else if (settings.preconditioner == "ifpack2_relaxation") {
    // Ifpack2::Relaxation knows its valid parameters without a matrix; the names are checked
    // here (with a suggestion), the values by Ifpack2 itself.
    Ifpack2::Relaxation<TpetraRowMatrix> relaxation(Teuchos::null);
    check_names(where, "ifpack2_relaxation", settings.ifpack2, names_of(*relaxation.getValidParameters()));
    try {
      relaxation.setParameters(effective_ifpack2_parameters(settings));
    } catch (const std::exception& e) {
      throw Error(where + ": preconditioner ifpack2_relaxation rejected the ifpack2 sublist: " +
                  clean_teuchos_message(e.what()));
    }
  }
}

// MueLu defaults, and why.
// - Coarse solver. MueLu's default coarse solver is Amesos2's KLU2, and on this platform
//   (Debian 12, Trilinos 13.2) KLU2 returns a wrong solution when the coarse matrix is spread
//   over more than one rank. Measured with benchmarks/solver_iterations.cpp (7-point
//   Laplacian, tolerance 1e-8): CG + MueLu with coarse KLU2 takes 7 iterations at 1 rank but
//   68-85 at 2 ranks (20^3) and 40 (40^3). Four symmetric Gauss-Seidel sweeps on the coarsest
//   level instead take 8 at 1 rank and 8-9 at 2 ranks, keep the V-cycle symmetric (CG needs
//   that), work on any number of ranks, and cost little because the coarsest level is small
//   ("coarse: max size"). Coarse ILUT: 8-12 iterations.
// - Smoother: symmetric Gauss-Seidel, one sweep. Ifpack2's relaxation default, Jacobi, took
//   24-25 CG iterations against 8-9.
// - Reuse: with reuse_preconditioner, "reuse: type" RP keeps the aggregates and the smoothed
//   prolongator P (and R = P^T) of the first setup; a refresh recomputes only the Galerkin
//   products R A P and the smoothers. That is right for matrices whose graph is fixed and whose
//   values change smoothly (particle operators between neighbour-list rebuilds).
// - Repartitioning is off unless the muelu sublist sets "repartition: enable": at 1-2 ranks it
//   did not reduce CG iterations (8-9 with or without, 20^3 and 40^3 Laplacian, see
//   benchmarks/solver_iterations.cpp) and it costs a Zoltan2 call per setup; it pays at many
//   ranks, where coarse levels spread thinly. When enabled, Zoltan2 partitions by the
//   coordinates given to LinearSolver::set_coordinates. The platform's other workaround,
//   KLU2 + repartitioning so that the coarsest level lives on one rank, holds only while
//   "repartition: min rows per proc" exceeds the coarsest level's size, so it is no default.
// Every default applies only when the user's muelu sublist does not set that key.
Teuchos::ParameterList effective_muelu_parameters(const LinearSolverSettings& settings, bool have_coordinates) {
  Teuchos::ParameterList list = settings.muelu;
  const std::string verbosity =
      settings.verbosity == "iterations" ? "medium" : (settings.verbosity == "summary" ? "low" : "none");
  set_if_absent(list, "verbosity", verbosity);
  if (!list.isParameter("coarse: type")) {
    list.set("coarse: type", std::string("RELAXATION"));
    Teuchos::ParameterList& coarse = list.sublist("coarse: params");
    set_if_absent(coarse, "relaxation: type", std::string("Symmetric Gauss-Seidel"));
    set_if_absent(coarse, "relaxation: sweeps", 4);
  }
  if (!list.isParameter("smoother: type")) {
    list.set("smoother: type", std::string("RELAXATION"));
    Teuchos::ParameterList& smoother = list.sublist("smoother: params");
    set_if_absent(smoother, "relaxation: type", std::string("Symmetric Gauss-Seidel"));
    set_if_absent(smoother, "relaxation: sweeps", 1);
  }
  if (settings.reuse_preconditioner) set_if_absent(list, "reuse: type", std::string("RP"));
  if (list.get("repartition: enable", false)) {
    set_if_absent(list, "repartition: partitioner", std::string("zoltan2"));
    set_if_absent(list, "repartition: start level", 1);
    set_if_absent(list, "repartition: min rows per proc", 2000);
    if (!have_coordinates) {
      throw Error("MueLu \"repartition: enable\" needs the particle positions: call "
                  "LinearSolver::set_coordinates before solve (Zoltan2 partitions coarse levels by position)");
    }
  }
  return list;
}

Teuchos::ParameterList effective_ifpack2_parameters(const LinearSolverSettings& settings) {
  Teuchos::ParameterList list = settings.ifpack2;
  if (settings.preconditioner == "ifpack2_relaxation") {
    // Symmetric, so it is a valid CG preconditioner; Jacobi via "relaxation: type".
    set_if_absent(list, "relaxation: type", std::string("Symmetric Gauss-Seidel"));
  }
  return list;
}

struct Preconditioner::Impl {
  std::string where;
  LinearSolverSettings settings;
  Teuchos::RCP<MueLuOperator> muelu;
  Teuchos::RCP<Ifpack2Preconditioner> ifpack2;
  Teuchos::RCP<TpetraMatrix> matrix;  // the matrix of the current setup
  std::uint64_t graph_version = 0;

  bool has_setup() const { return !muelu.is_null() || !ifpack2.is_null(); }
};

Preconditioner::Preconditioner(std::string where, const LinearSolverSettings& settings)
    : impl_(std::make_unique<Impl>()) {
  impl_->where = std::move(where);
  impl_->settings = settings;
}

Preconditioner::~Preconditioner() = default;

void Preconditioner::reset() {
  impl_->muelu = Teuchos::null;
  impl_->ifpack2 = Teuchos::null;
  impl_->matrix = Teuchos::null;
  impl_->graph_version = 0;
}

Preconditioner::Update Preconditioner::update(const Teuchos::RCP<TpetraMatrix>& matrix, std::uint64_t graph_version,
                                              const Teuchos::RCP<TpetraMultiVector>& coordinates) {
  Impl& p = *impl_;
  const std::string& kind = p.settings.preconditioner;
  if (kind == "none") return {};
  const bool reuse = p.settings.reuse_preconditioner && p.has_setup() && graph_version == p.graph_version &&
                     matrix.get() == p.matrix.get();
  try {
    if (kind == "muelu") {
      if (reuse) {
        MueLu::ReuseTpetraPreconditioner(matrix, *p.muelu);
      } else {
        reset();
        Teuchos::ParameterList list = effective_muelu_parameters(p.settings, !coordinates.is_null());
        if (!coordinates.is_null()) list.sublist("user data").set("Coordinates", coordinates);
        Teuchos::RCP<TpetraOperator> op = matrix;
        p.muelu = MueLu::CreateTpetraPreconditioner(op, list);
      }
    } else {
      if (reuse) {
        // Same matrix object on the same graph: the symbolic setup (initialize) stands.
        p.ifpack2->compute();
      } else {
        reset();
        p.ifpack2 = Ifpack2::Factory::create<TpetraRowMatrix>(ifpack2_type(kind), matrix);
        p.ifpack2->setParameters(effective_ifpack2_parameters(p.settings));
        p.ifpack2->initialize();
        p.ifpack2->compute();
      }
    }
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    reset();
    throw Error(p.where + ": setting up preconditioner " + kind + " failed: " + clean_teuchos_message(e.what()));
  }
  p.matrix = matrix;
  p.graph_version = graph_version;
  Update result;
  result.reused = reuse;
  if (!p.muelu.is_null()) result.op = p.muelu;
  else result.op = p.ifpack2;
  return result;
}

}  // namespace ispg::linalg_detail
