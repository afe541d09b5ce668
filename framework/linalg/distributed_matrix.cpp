#include "framework/linalg/distributed_matrix.hpp"

#include <Teuchos_DefaultMpiComm.hpp>
#include <Tpetra_CrsGraph.hpp>
#include <Tpetra_Export.hpp>
#include <Tpetra_Vector.hpp>

#include <algorithm>
#include <atomic>
#include <sstream>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "framework/core/error.hpp"
#include "framework/linalg/tpetra_backend.hpp"
#include "framework/parallel/collective_error.hpp"
#include "framework/parallel/communicator.hpp"

// Why owned rows + "shared" rows (rows this rank contributes to but does not own) with one
// Export(ADD), and not Tpetra's nonlocal insertion (sumIntoGlobalValues on a row the rank
// does not own, then globalAssemble()):
//  - the shared graph, the owned graph and the Export plan are built once in end_pattern()
//    and reused by every refill; globalAssemble() builds a new nonlocal map, matrix and
//    Export (all collective, with a directory lookup) on every fill;
//  - add() stays purely local and checks each entry against the graph, so "entry not in the
//    pattern" is reported where it happens (row and column id); with a static graph,
//    globalAssemble() silently ignores (row, column) pairs that are not in the graph (Tpetra
//    13.2 documentation of sumIntoGlobalValues);
//  - the ids that have no owner are found once, collectively, in end_pattern(), and reported
//    on every rank instead of hanging or silently dropping contributions.
// Owned rows are summed straight into the owned matrix and only the shared rows travel
// (Nalu-Wind's owned / shared-not-owned split). A first version summed every row into one
// overlapping matrix (owned ids first) and exported all of it: Tpetra's local copy of the
// owned rows inside that Export cost 130 ms per refill at 64,000 rows (7-point stencil), more
// than all the add() calls; the shared-rows Export costs about 0.1 ms at 1 rank.

namespace ispg {

namespace {

using linalg_detail::TpetraGraph;
using linalg_detail::TpetraGO;
using linalg_detail::TpetraLO;
using linalg_detail::TpetraMap;
using linalg_detail::TpetraMatrix;
using TpetraExport = Tpetra::Export<>;

std::atomic<std::uint64_t> next_graph_version{1};

const auto kInvalidLO = Teuchos::OrdinalTraits<TpetraLO>::invalid();

Teuchos::RCP<const TpetraMap> make_map(const std::vector<GlobalId>& ids,
                                       const Teuchos::RCP<const Teuchos::Comm<int>>& comm) {
  const auto global_count = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  const Teuchos::ArrayView<const TpetraGO> view(ids.data(), static_cast<int>(ids.size()));
  // Index base 0: every id is checked to be >= 0 in the constructor.
  return Teuchos::rcp(new TpetraMap(global_count, view, 0, comm));
}

void sort_unique(std::vector<GlobalId>& ids) {
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
}

/// Collective: the same ispg::Error on every rank if any rank found a problem, so a bad id
/// found on one rank cannot leave the others waiting in the next collective call.
void throw_if_any_rank_failed(MPI_Comm comm, const std::string& local_problem) {
  throw_if_any_rank(local_problem.empty() ? local_problem : "DistributedMatrix: " + local_problem,
                    Communicator(comm));
}

}  // namespace

struct DistributedMatrix::Impl {
  enum class State { no_pattern, building_pattern, filling, complete };

  MPI_Comm comm = MPI_COMM_NULL;
  Teuchos::RCP<const Teuchos::Comm<int>> teuchos_comm;
  std::vector<GlobalId> owned_rows;
  Teuchos::RCP<const TpetraMap> owned_map;

  // Pattern being declared (begin_pattern .. end_pattern). Owned rows are indexed by their
  // local index; rows owned elsewhere by id.
  std::vector<std::vector<GlobalId>> owned_pattern;
  std::unordered_map<GlobalId, std::vector<GlobalId>> shared_pattern;

  // Built by end_pattern(): the owned matrix the solvers see (owned rows are summed into it
  // directly), the matrix of shared rows, and the plan that adds the second into the first.
  Teuchos::RCP<const TpetraMap> shared_map;
  Teuchos::RCP<TpetraMatrix> shared_matrix;
  Teuchos::RCP<TpetraMatrix> owned_matrix;
  Teuchos::RCP<const TpetraExport> exporter;

  // Direct access to a matrix's local values: row offsets and sorted local column indices of
  // its (fixed) graph, copied once per pattern, and the values array, fetched again by every
  // zero(). Summing through these skips Tpetra's per-call overhead in sumInto*Values
  // (about 0.5 us per call in Trilinos 13.2). The Node is Serial, so the host values are the
  // values Tpetra computes with (a Kokkos DualView over one memory space holds one array).
  struct DirectValues {
    std::vector<std::size_t> row_start;
    std::vector<TpetraLO> cols;
    double* values = nullptr;

    void capture_graph(const TpetraMatrix& matrix) {
      const auto graph = matrix.getCrsGraph()->getLocalGraphHost();
      row_start.assign(graph.row_map.data(), graph.row_map.data() + graph.row_map.extent(0));
      cols.assign(graph.entries.data(), graph.entries.data() + graph.entries.extent(0));
      for (std::size_t r = 0; r + 1 < row_start.size(); ++r)
        if (!std::is_sorted(cols.begin() + static_cast<std::ptrdiff_t>(row_start[r]),
                            cols.begin() + static_cast<std::ptrdiff_t>(row_start[r + 1])))
          throw Error("DistributedMatrix: internal error, Tpetra left the column indices of a row unsorted");
    }
    void capture_values(const TpetraMatrix& matrix) { values = matrix.getLocalMatrixHost().values.data(); }

    /// Sums vals into (local_row, local_cols[k]); returns the index of the first entry that
    /// is not in the graph, or n if all were summed.
    int sum(TpetraLO local_row, const TpetraLO* local_cols, const double* vals, int n) const {
      const auto first = cols.begin() + static_cast<std::ptrdiff_t>(row_start[static_cast<std::size_t>(local_row)]);
      const auto last = cols.begin() + static_cast<std::ptrdiff_t>(row_start[static_cast<std::size_t>(local_row) + 1]);
      for (int k = 0; k < n; ++k) {
        const auto it = std::lower_bound(first, last, local_cols[k]);
        if (it == last || *it != local_cols[k]) return k;
        values[it - cols.begin()] += vals[k];
      }
      return n;
    }
  };
  DirectValues owned_direct, shared_direct;

  // set_local_ids(): for each local particle, its row in the owned or the shared matrix
  // (-1 if neither) and its column in each matrix (-1 if absent).
  struct LocalTranslation {
    std::vector<GlobalId> ids;
    std::vector<TpetraLO> owned_row, shared_row, owned_col, shared_col;
  } translation;
  std::vector<TpetraLO> scratch;  // translated columns of one add/add_local call

  State state = State::no_pattern;
  std::uint64_t graph_version = 0;

  void require(State wanted, const char* operation) const {
    if (state == wanted) return;
    static const char* names[] = {"no pattern (call begin_pattern/add_pattern/end_pattern)",
                                  "declaring the pattern (call end_pattern first)",
                                  "filling values (call end_fill first)",
                                  "complete (call zero() before adding values again)"};
    throw Error(std::string("DistributedMatrix::") + operation + ": not allowed while the matrix is " +
                names[static_cast<int>(state)]);
  }

  void build_graph();
  std::string check_that_every_id_has_an_owner() const;
  std::string describe_missing_entry(const TpetraMatrix& matrix, GlobalId row, const GlobalId* cols, int n) const;
};

DistributedMatrix::DistributedMatrix(MPI_Comm comm, const std::vector<GlobalId>& owned_rows)
    : impl_(std::make_unique<Impl>()) {
  impl_->comm = comm;
  impl_->teuchos_comm = Teuchos::rcp(new Teuchos::MpiComm<int>(comm));
  impl_->owned_rows = owned_rows;

  std::string problem;
  std::unordered_set<GlobalId> seen;
  seen.reserve(owned_rows.size());
  for (std::size_t i = 0; i < owned_rows.size() && problem.empty(); ++i) {
    if (owned_rows[i] < 0) {
      problem = "owned row " + std::to_string(i) + " has id " + std::to_string(owned_rows[i]) +
                "; global ids must be >= 0";
    } else if (!seen.insert(owned_rows[i]).second) {
      problem = "id " + std::to_string(owned_rows[i]) + " appears twice in the owned rows (entry " +
                std::to_string(i) + "); each owned id must be listed once";
    }
  }
  throw_if_any_rank_failed(comm, problem);
  impl_->owned_map = make_map(owned_rows, impl_->teuchos_comm);
  // One owner per id: Tpetra's uniqueness test is collective (a directory lookup), done once.
  if (!impl_->owned_map->isOneToOne()) {
    throw Error("DistributedMatrix: some global id is owned by more than one rank; "
                "each particle id must be owned by exactly one rank");
  }
}

DistributedMatrix::~DistributedMatrix() = default;
DistributedMatrix::DistributedMatrix(DistributedMatrix&&) noexcept = default;
DistributedMatrix& DistributedMatrix::operator=(DistributedMatrix&&) noexcept = default;

void DistributedMatrix::begin_pattern() {
  Impl& m = *impl_;
  m.owned_pattern.assign(m.owned_rows.size(), {});
  m.shared_pattern.clear();
  m.shared_map = Teuchos::null;
  m.shared_matrix = Teuchos::null;
  m.owned_matrix = Teuchos::null;
  m.exporter = Teuchos::null;
  m.translation = {};
  m.state = Impl::State::building_pattern;
}

void DistributedMatrix::add_pattern(GlobalId row, const GlobalId* cols, int n) {
  Impl& m = *impl_;
  m.require(Impl::State::building_pattern, "add_pattern");
  const TpetraLO local = m.owned_map->getLocalElement(row);
  std::vector<GlobalId>& target =
      local != kInvalidLO ? m.owned_pattern[static_cast<std::size_t>(local)] : m.shared_pattern[row];
  target.insert(target.end(), cols, cols + n);
}

std::string DistributedMatrix::Impl::check_that_every_id_has_an_owner() const {
  // Ids this rank refers to but does not own: rows it contributes to and columns.
  std::vector<GlobalId> foreign;
  for (const auto& [row, cols] : shared_pattern) {
    foreign.push_back(row);
    for (GlobalId c : cols)
      if (!owned_map->isNodeGlobalElement(c)) foreign.push_back(c);
  }
  for (const auto& cols : owned_pattern)
    for (GlobalId c : cols)
      if (!owned_map->isNodeGlobalElement(c)) foreign.push_back(c);
  sort_unique(foreign);
  std::vector<int> owner(foreign.size(), -1);
  // Collective on every rank, also those with nothing to look up.
  owned_map->getRemoteIndexList(
      Teuchos::ArrayView<const TpetraGO>(foreign.data(), static_cast<int>(foreign.size())),
      Teuchos::ArrayView<int>(owner.data(), static_cast<int>(owner.size())));
  std::unordered_set<GlobalId> orphans;
  for (std::size_t i = 0; i < foreign.size(); ++i)
    if (owner[i] < 0) orphans.insert(foreign[i]);
  if (orphans.empty()) return {};

  // Name the first offending entry, row first, so the caller can find the particle.
  auto describe = [&](GlobalId row, const std::vector<GlobalId>& cols) -> std::string {
    if (orphans.count(row))
      return "row id " + std::to_string(row) + " received contributions but is owned by no rank";
    for (GlobalId c : cols)
      if (orphans.count(c))
        return "column id " + std::to_string(c) + " in row " + std::to_string(row) +
               " is owned by no rank";
    return {};
  };
  for (std::size_t i = 0; i < owned_pattern.size(); ++i) {
    std::string d = describe(owned_rows[i], owned_pattern[i]);
    if (!d.empty()) return d + " (" + std::to_string(orphans.size()) + " such ids on this rank)";
  }
  for (const auto& [row, cols] : shared_pattern) {
    std::string d = describe(row, cols);
    if (!d.empty()) return d + " (" + std::to_string(orphans.size()) + " such ids on this rank)";
  }
  return "ids owned by no rank";
}

void DistributedMatrix::Impl::build_graph() {
  for (auto& cols : owned_pattern) sort_unique(cols);
  std::vector<GlobalId> shared_rows;
  shared_rows.reserve(shared_pattern.size());
  for (auto& [row, cols] : shared_pattern) {
    sort_unique(cols);
    shared_rows.push_back(row);
  }
  std::sort(shared_rows.begin(), shared_rows.end());

  throw_if_any_rank_failed(comm, check_that_every_id_has_an_owner());

  auto make_graph = [](const Teuchos::RCP<const TpetraMap>& rows, const std::vector<std::size_t>& lengths) {
    return Teuchos::rcp(new TpetraGraph(
        rows, Teuchos::ArrayView<const std::size_t>(lengths.data(), static_cast<int>(lengths.size()))));
  };
  auto insert_row = [](TpetraGraph& graph, GlobalId row, const std::vector<GlobalId>& cols) {
    graph.insertGlobalIndices(row, static_cast<TpetraLO>(cols.size()), cols.data());
  };

  // The shared rows and the plan that sends them to their owners.
  shared_map = make_map(shared_rows, teuchos_comm);
  std::vector<std::size_t> lengths;
  for (GlobalId row : shared_rows) lengths.push_back(shared_pattern[row].size());
  auto shared_graph = make_graph(shared_map, lengths);
  for (GlobalId row : shared_rows) insert_row(*shared_graph, row, shared_pattern[row]);
  shared_graph->fillComplete(owned_map, owned_map);
  exporter = Teuchos::rcp(new TpetraExport(shared_map, owned_map));

  // The pattern other ranks contribute to this rank's rows, merged into the owned pattern:
  // the owned graph is the union over ranks, allocated exactly.
  Teuchos::RCP<const TpetraGraph> const_shared = shared_graph;
  Teuchos::RCP<TpetraGraph> received =
      Tpetra::exportAndFillCompleteCrsGraph<TpetraGraph>(const_shared, *exporter, owned_map, owned_map);
  const auto received_rows = received->getRowMap();
  const auto received_cols = received->getColMap();
  for (std::size_t i = 0; i < received_rows->getNodeNumElements(); ++i) {
    const auto local = static_cast<TpetraLO>(i);
    typename TpetraGraph::local_inds_host_view_type cols;
    received->getLocalRowView(local, cols);
    if (cols.extent(0) == 0) continue;
    const TpetraLO owned_local = owned_map->getLocalElement(received_rows->getGlobalElement(local));
    if (owned_local == kInvalidLO) throw Error("DistributedMatrix: internal error, received a row this rank does not own");
    auto& target = owned_pattern[static_cast<std::size_t>(owned_local)];
    for (std::size_t j = 0; j < cols.extent(0); ++j) target.push_back(received_cols->getGlobalElement(cols(j)));
    sort_unique(target);
  }
  lengths.clear();
  for (const auto& cols : owned_pattern) lengths.push_back(cols.size());
  auto owned_graph = make_graph(owned_map, lengths);
  for (std::size_t i = 0; i < owned_rows.size(); ++i) insert_row(*owned_graph, owned_rows[i], owned_pattern[i]);
  owned_graph->fillComplete(owned_map, owned_map);

  shared_matrix = Teuchos::rcp(new TpetraMatrix(shared_graph));
  owned_matrix = Teuchos::rcp(new TpetraMatrix(owned_graph));
  owned_direct.capture_graph(*owned_matrix);
  shared_direct.capture_graph(*shared_matrix);
  owned_direct.capture_values(*owned_matrix);
  shared_direct.capture_values(*shared_matrix);

  owned_pattern = {};
  shared_pattern = {};
}

void DistributedMatrix::end_pattern() {
  Impl& m = *impl_;
  m.require(Impl::State::building_pattern, "end_pattern");
  m.build_graph();
  m.graph_version = next_graph_version.fetch_add(1);
  m.state = Impl::State::filling;  // a matrix built on a graph starts zeroed and fill-active
}

void DistributedMatrix::zero() {
  Impl& m = *impl_;
  if (m.state == Impl::State::no_pattern || m.state == Impl::State::building_pattern)
    m.require(Impl::State::filling, "zero");
  if (m.state == Impl::State::complete) {
    m.owned_matrix->resumeFill();
    m.shared_matrix->resumeFill();
  }
  m.owned_matrix->setAllToScalar(0.0);
  m.shared_matrix->setAllToScalar(0.0);
  m.owned_direct.capture_values(*m.owned_matrix);
  m.shared_direct.capture_values(*m.shared_matrix);
  m.state = Impl::State::filling;
}

std::string DistributedMatrix::Impl::describe_missing_entry(const TpetraMatrix& matrix, GlobalId row,
                                                           const GlobalId* cols, int n) const {
  const TpetraLO local_row = matrix.getRowMap()->getLocalElement(row);
  const auto col_map = matrix.getColMap();
  typename TpetraGraph::local_inds_host_view_type local_cols;
  matrix.getCrsGraph()->getLocalRowView(local_row, local_cols);
  for (int k = 0; k < n; ++k) {
    const TpetraLO lc = col_map->getLocalElement(cols[k]);
    bool found = false;
    for (std::size_t j = 0; j < local_cols.extent(0) && !found; ++j) found = local_cols(j) == lc;
    if (lc == kInvalidLO || !found)
      return "entry (row " + std::to_string(row) + ", column " + std::to_string(cols[k]) +
             ") is not in the pattern declared with add_pattern";
  }
  return "an entry of row " + std::to_string(row) + " is not in the pattern";
}

void DistributedMatrix::add(GlobalId row, const GlobalId* cols, const double* vals, int n) {
  Impl& m = *impl_;
  m.require(Impl::State::filling, "add");
  bool owned = true;
  TpetraLO local_row = m.owned_map->getLocalElement(row);
  if (local_row == kInvalidLO) {
    owned = false;
    local_row = m.shared_map->getLocalElement(row);
    if (local_row == kInvalidLO) {
      throw Error("DistributedMatrix::add: row " + std::to_string(row) +
                  " is neither owned by this rank nor declared on it with add_pattern");
    }
  }
  const TpetraMatrix& target = owned ? *m.owned_matrix : *m.shared_matrix;
  const auto& col_map = *target.getColMap();
  m.scratch.resize(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) m.scratch[static_cast<std::size_t>(k)] = col_map.getLocalElement(cols[k]);
  const auto& direct = owned ? m.owned_direct : m.shared_direct;
  if (direct.sum(local_row, m.scratch.data(), vals, n) != n)
    throw Error("DistributedMatrix::add: " + m.describe_missing_entry(target, row, cols, n));
}

void DistributedMatrix::set_local_ids(const std::vector<GlobalId>& local_ids, bool allow_unknown) {
  Impl& m = *impl_;
  if (m.state == Impl::State::no_pattern || m.state == Impl::State::building_pattern)
    m.require(Impl::State::filling, "set_local_ids");
  auto& t = m.translation;
  t.ids = local_ids;
  const std::size_t n = local_ids.size();
  t.owned_row.assign(n, kInvalidLO);
  t.shared_row.assign(n, kInvalidLO);
  t.owned_col.assign(n, kInvalidLO);
  t.shared_col.assign(n, kInvalidLO);
  const auto owned_cols = m.owned_matrix->getColMap();
  const auto shared_cols = m.shared_matrix->getColMap();
  for (std::size_t p = 0; p < n; ++p) {
    const GlobalId id = local_ids[p];
    t.owned_row[p] = m.owned_map->getLocalElement(id);
    t.shared_row[p] = m.shared_map->getLocalElement(id);
    t.owned_col[p] = owned_cols->getLocalElement(id);
    t.shared_col[p] = shared_cols->getLocalElement(id);
    if (!allow_unknown && t.owned_row[p] == kInvalidLO && t.shared_row[p] == kInvalidLO &&
        t.owned_col[p] == kInvalidLO && t.shared_col[p] == kInvalidLO) {
      t = {};
      throw Error("DistributedMatrix::set_local_ids: local particle " + std::to_string(p) + " (id " +
                  std::to_string(id) + ") is neither owned by this rank nor in its pattern");
    }
  }
}

void DistributedMatrix::add_local(LocalIndex row, const LocalIndex* cols, const double* vals, int n) {
  Impl& m = *impl_;
  m.require(Impl::State::filling, "add_local");
  auto& t = m.translation;
  const auto count = static_cast<LocalIndex>(t.ids.size());
  if (row < 0 || row >= count) {
    throw Error("DistributedMatrix::add_local: local row " + std::to_string(row) + " outside [0, " +
                std::to_string(count) + ") given to set_local_ids");
  }
  const auto r = static_cast<std::size_t>(row);
  const bool owned = t.owned_row[r] != kInvalidLO;
  if (!owned && t.shared_row[r] == kInvalidLO) {
    throw Error("DistributedMatrix::add_local: row of local particle " + std::to_string(row) + " (id " +
                std::to_string(t.ids[r]) + ") is neither owned by this rank nor declared with add_pattern");
  }
  const std::vector<TpetraLO>& col_of = owned ? t.owned_col : t.shared_col;
  m.scratch.resize(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    if (cols[k] < 0 || cols[k] >= count) {
      throw Error("DistributedMatrix::add_local: local column " + std::to_string(cols[k]) + " outside [0, " +
                  std::to_string(count) + ") given to set_local_ids");
    }
    m.scratch[static_cast<std::size_t>(k)] = col_of[static_cast<std::size_t>(cols[k])];
  }
  const TpetraMatrix& target = owned ? *m.owned_matrix : *m.shared_matrix;
  const auto& direct = owned ? m.owned_direct : m.shared_direct;
  if (direct.sum(owned ? t.owned_row[r] : t.shared_row[r], m.scratch.data(), vals, n) != n) {
    std::vector<GlobalId> ids(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) ids[static_cast<std::size_t>(k)] = t.ids[static_cast<std::size_t>(cols[k])];
    throw Error("DistributedMatrix::add_local: " + m.describe_missing_entry(target, t.ids[r], ids.data(), n));
  }
}

void DistributedMatrix::locate_local(LocalIndex row, const LocalIndex* cols, int n, std::int32_t* out) const {
  const Impl& m = *impl_;
  const auto& t = m.translation;
  const auto count = static_cast<LocalIndex>(t.ids.size());
  if (row < 0 || row >= count)
    throw Error("DistributedMatrix::locate_local: local row " + std::to_string(row) + " outside [0, " +
                std::to_string(count) + ") given to set_local_ids");
  const auto r = static_cast<std::size_t>(row);
  const bool owned = t.owned_row[r] != kInvalidLO;
  if (!owned && t.shared_row[r] == kInvalidLO)
    throw Error("DistributedMatrix::locate_local: row of local particle " + std::to_string(row) + " (id " +
                std::to_string(t.ids[r]) + ") is neither owned by this rank nor declared with add_pattern");
  const auto& direct = owned ? m.owned_direct : m.shared_direct;
  const std::vector<TpetraLO>& col_of = owned ? t.owned_col : t.shared_col;
  const auto local_row = static_cast<std::size_t>(owned ? t.owned_row[r] : t.shared_row[r]);
  const auto first = direct.cols.begin() + static_cast<std::ptrdiff_t>(direct.row_start[local_row]);
  const auto last = direct.cols.begin() + static_cast<std::ptrdiff_t>(direct.row_start[local_row + 1]);
  for (int k = 0; k < n; ++k) {
    const TpetraLO c = cols[k] >= 0 && cols[k] < count ? col_of[static_cast<std::size_t>(cols[k])] : kInvalidLO;
    const auto it = std::lower_bound(first, last, c);
    if (c == kInvalidLO || it == last || *it != c)
      throw Error("DistributedMatrix::locate_local: entry (local " + std::to_string(row) + ", local " +
                  std::to_string(cols[k]) + ") is not in the pattern");
    const auto index = static_cast<std::int32_t>(it - direct.cols.begin());
    // Owned entries are slots >= 0, shared ones -1, -2, ...
    out[k] = owned ? index : -index - 1;
  }
}

void DistributedMatrix::add_at(std::int32_t slot, double value) {
  Impl& m = *impl_;
  if (slot >= 0) {
    m.owned_direct.values[slot] += value;
  } else {
    m.shared_direct.values[-(slot + 1)] += value;
  }
}

void DistributedMatrix::end_fill() {
  Impl& m = *impl_;
  m.require(Impl::State::filling, "end_fill");
  m.shared_matrix->fillComplete(m.owned_map, m.owned_map);
  // The shared map holds no owned id, so the Export has no "same" or permuted rows: every
  // received entry is summed onto the owned values (ADD).
  m.owned_matrix->doExport(*m.shared_matrix, *m.exporter, Tpetra::ADD);
  m.owned_matrix->fillComplete(m.owned_map, m.owned_map);
  m.state = Impl::State::complete;
}

std::vector<double> DistributedMatrix::apply(const std::vector<double>& x_owned) const {
  const Impl& m = *impl_;
  m.require(Impl::State::complete, "apply");
  if (x_owned.size() != m.owned_rows.size()) {
    throw Error("DistributedMatrix::apply: x has " + std::to_string(x_owned.size()) +
                " entries; the matrix owns " + std::to_string(m.owned_rows.size()) + " rows on this rank");
  }
  auto x = linalg_detail::to_tpetra(m.owned_map, x_owned);
  linalg_detail::TpetraMultiVector y(m.owned_map, 1);
  m.owned_matrix->apply(*x, y);
  std::vector<double> result;
  linalg_detail::from_tpetra(y, result);
  return result;
}

long long DistributedMatrix::global_rows() const {
  return static_cast<long long>(impl_->owned_map->getGlobalNumElements());
}

long long DistributedMatrix::global_nonzeros() const {
  const Impl& m = *impl_;
  if (m.owned_matrix.is_null()) return 0;
  return static_cast<long long>(m.owned_matrix->getCrsGraph()->getGlobalNumEntries());
}

int DistributedMatrix::owned_row_count() const { return static_cast<int>(impl_->owned_rows.size()); }
const std::vector<GlobalId>& DistributedMatrix::owned_rows() const { return impl_->owned_rows; }
MPI_Comm DistributedMatrix::comm() const { return impl_->comm; }
bool DistributedMatrix::is_fill_complete() const { return impl_->state == Impl::State::complete; }
std::uint64_t DistributedMatrix::graph_version() const { return impl_->graph_version; }

namespace linalg_detail {

Teuchos::RCP<TpetraMatrix> MatrixAccess::owned_matrix(const DistributedMatrix& matrix) {
  matrix.impl_->require(DistributedMatrix::Impl::State::complete, "solve");
  return matrix.impl_->owned_matrix;
}

Teuchos::RCP<const TpetraMap> MatrixAccess::owned_map(const DistributedMatrix& matrix) {
  return matrix.impl_->owned_map;
}

Teuchos::RCP<TpetraMultiVector> to_tpetra(const Teuchos::RCP<const TpetraMap>& map,
                                          const std::vector<double>& values) {
  auto vector = Teuchos::rcp(new TpetraMultiVector(map, 1));
  auto data = vector->getDataNonConst(0);
  std::copy(values.begin(), values.end(), data.begin());
  return vector;
}

void from_tpetra(const TpetraMultiVector& vector, std::vector<double>& values) {
  auto data = vector.getData(0);
  values.assign(data.begin(), data.end());
}

}  // namespace linalg_detail
}  // namespace ispg
